// Limits against hostile input (spec/format.md, "Limits"). Exceeding one is an
// error diagnostic, never a crash or unbounded memory.
#pragma once

#include <cstddef>
#include <cstdint>

namespace benchlog {

struct limits {
   std::size_t max_line_length = 16u << 20;          // bytes in one line (a setup block is many lines)
   std::size_t max_progress_samples = 1000000;       // samples in one progress row
   std::size_t max_properties = 1900;                // run or progress properties of one planner
   std::size_t max_experiment_properties = 1900;     // SQLite allows 2000 columns per table
   std::size_t max_planners = 100000;
   std::uint64_t max_runs = 100000000;               // rows of one planner
   std::size_t max_enum_values = 100000;
   std::uint64_t max_input_size = std::uint64_t( 64 ) << 30;   // 64 GiB
};

}  // namespace benchlog
