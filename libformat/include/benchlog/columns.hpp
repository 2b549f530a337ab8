// The database column a property name becomes, as ompl_benchmark_statistics
// names it (spec/database.md). One definition for the validator's collision
// checks and the converters' column names.
#pragma once

#include <string>
#include <string_view>

namespace benchlog {

// A run or progress property: words joined by '_' ("solution length" -> "solution_length").
std::string run_column_name( std::string_view name );
// An experiment property: words run together, '-' -> '_'
// ("wall height" -> "wallheight", "n - k" -> "n_k").
std::string experiment_column_name( std::string_view name );

}  // namespace benchlog
