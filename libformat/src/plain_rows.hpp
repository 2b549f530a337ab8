// The validator's fast path for a whole run row at once: the row's bytes as bit
// masks, and each check (separators, points, BOOLEAN cells, DBL_MAX) done for
// every cell of 64 bytes by a few bit operations instead of a loop per cell
// (cell_check.hpp's plain_run_row, which it agrees with on every row). Needs
// BMI2 (pext, pdep), and is fastest with AVX-512; elsewhere, and for planners with text columns or more than
// 128, the cell-by-cell scanner runs.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "cell_check.hpp"

namespace benchlog::detail {

// A planner's run columns as plain_run_row_masked checks them.
struct run_row_rules {
   std::vector< column_rule > columns;
   // Bit k for column k (when masked):
   std::uint64_t no_point[ 2 ] = {};   // BOOLEAN, INTEGER, ENUM
   std::uint64_t boolean[ 2 ] = {};
   std::uint64_t enums[ 2 ] = {};      // checked one by one (bounds, at most 9 digits)
   // Numbers only, at most 128 columns, and the CPU has BMI2: the masks apply,
   // found with SSE2 16 bytes at a time or with AVX-512 64 at a time.
   enum { no_masks, sse2, avx512 } masks = no_masks;
};

run_row_rules make_run_row_rules( std::vector< column_rule > columns );

// The verdict of plain_run_row( line, readable_end, rules.columns ), faster.
bool plain_run_row_masked( std::string_view line, const char* readable_end, const run_row_rules& rules ) noexcept;

}  // namespace benchlog::detail
