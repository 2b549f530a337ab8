// The tables of spec/csv.md (runs, progress, experiments, planners) as typed
// columns for pandas, filled in C++ and handed over as NumPy arrays in one piece.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/csv.hpp"
#include "benchlog/model.hpp"
#include "benchlog/value.hpp"

namespace benchlog::python {

// The dtype a column gets: float64, Int64 (with a mask), boolean (with a mask), object.
enum class column_kind : std::uint8_t { boolean, integer, real, text };

struct column {
   std::string name;
   column_kind kind = column_kind::text;
   std::vector< double > reals;            // real: NaN for a missing value
   std::vector< std::int64_t > integers;   // integer and boolean values
   std::vector< std::uint8_t > missing;    // integer and boolean: 1 where the cell is empty
   std::vector< std::string_view > texts;  // text: a null view where the cell is empty
   std::deque< std::string > owned;        // texts not in the document (experiments.version)
   bool as_text = false;                   // a value of another kind came: rebuilt as text
   const enum_decl* enumeration = nullptr; // every declaration ENUM of this enum: a Categorical
};

// The enum an ENUM property of that name takes its descriptions from, or nullptr.
const enum_decl* enum_named( const document& doc, std::string_view name ) noexcept;

// The type of a planner parameter, which a log does not declare, from its text:
// "true"/"false" boolean, [+-]?[0-9]+ integer, a decimal, nan or inf real, else text.
value_kind parameter_kind( std::string_view cell ) noexcept;

// The columns of one table of `doc`: names and order from csv::writer (the CSV
// header), values read by interpret() as the declared type of their property says.
// A column whose declared types differ between planners takes the wider kind
// (boolean < integer < real < text). Every table starts with the keys of
// spec/csv.md, added where the CSV writer has not got them: experimentid (1, the
// log's experiment; `id` in experiments), experiment, planner, and in runs and
// progress `run` (the run's index in its planner).
// Planner parameters are typed by parameter_kind(), a column by its widest value.
// Views point into `doc`. No Python calls.
std::vector< column > build_table( const document& doc, csv::table which );

// [(name, kind, values, mask, labels)] with kind "real" | "integer" | "boolean" |
// "enum" | "text": values a NumPy array (a list of str/None for text; the indices
// for enum), mask a bool array or None, labels the enum's descriptions or None.
pybind11::list to_python( std::vector< column >&& columns );

}  // namespace benchlog::python
