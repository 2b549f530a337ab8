// The validator's fast path for a whole run or progress row at once: the row's
// bytes as bit masks (byte_masks.hpp), and each check (separators, points,
// BOOLEAN cells, DBL_MAX, samples) done for every cell of 64 bytes by a few bit
// operations instead of a loop per cell. The verdicts are those of cell_check.hpp's
// plain_run_row and plain_progress_row on every row. Needs BMI2 (pext, pdep), and
// is fastest with AVX-512; elsewhere, and for columns of text, the cell-by-cell
// scanners run.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "cell_check.hpp"

namespace benchlog::detail {

enum class row_masks_with { none, sse2, avx512 };

// What this CPU can run: masks need BMI2, and are fastest with AVX-512.
row_masks_with row_masks_of_this_cpu() noexcept;

// A planner's run columns as plain_run_row_masked checks them.
struct run_row_rules {
   std::vector< column_rule > columns;
   // Bit k for column k (when masked):
   std::uint64_t no_point[ 2 ] = {};   // BOOLEAN, INTEGER, ENUM
   std::uint64_t boolean[ 2 ] = {};
   std::uint64_t enums[ 2 ] = {};      // checked one by one (bounds, at most 9 digits)
   // Numbers only, at most 128 columns, and the CPU has BMI2: the masks apply,
   // found with SSE2 16 bytes at a time or with AVX-512 64 at a time.
   row_masks_with masks = row_masks_with::none;
};

run_row_rules make_run_row_rules( std::vector< column_rule > columns );

// The verdict of plain_run_row( line, readable_end, rules.columns ), faster.
bool plain_run_row_masked( std::string_view line, const char* readable_end, const run_row_rules& rules ) noexcept;

// A planner's progress columns as plain_progress_row_masked checks them.
struct progress_row_rules {
   std::vector< column_rule > columns;
   std::size_t time_column = 0;   // columns.size() when there is none
   // For a 64-byte word whose first value is of column c (index c), bit j for its
   // j-th value: of a BOOLEAN, INTEGER column; of a BOOLEAN column; of the time column.
   std::vector< std::uint64_t > no_point, boolean, time;
   // For a word that starts n commas into a sample (index n, 0 to P), bit t for
   // its t-th ',' or ';': a ';' (every P + 1-th).
   std::vector< std::uint64_t > sample_end;
   // REAL, INTEGER or BOOLEAN only, 1 to 63 columns, and BMI2.
   row_masks_with masks = row_masks_with::none;
};

progress_row_rules make_progress_row_rules( std::vector< column_rule > columns, std::size_t time_column );

// The verdict of plain_progress_row( line, readable_end, rules.columns,
// rules.time_column, times, max_times ), faster.
bool plain_progress_row_masked( std::string_view line, const char* readable_end, const progress_row_rules& rules, std::string_view* times, std::size_t max_times ) noexcept;

}  // namespace benchlog::detail
