// Text helpers of the report: escaping of hostile database text, number formatting.
#pragma once

#include <string>
#include <string_view>

namespace benchlog::report::detail {

// Escapes text for HTML and SVG content and attribute values: & < > " ' become
// entities, invalid UTF-8 and control characters (except tab and newline) become
// U+FFFD, so any byte string from the database gives well-formed markup.
std::string escape( std::string_view text );

// The text cut to at most max_chars code points, with an ellipsis if it was longer
// (invalid UTF-8 bytes become U+FFFD; the result still needs escape()).
std::string truncate( std::string_view text, std::size_t max_chars );

// Number of code points (invalid bytes count as one each).
std::size_t display_length( std::string_view text );

// A number for people: up to `digits` significant digits, no trailing zeros,
// exponent form only for very large or small magnitudes.
std::string format_number( double value, int digits = 4 );

// A number for machines (data- attributes that tests compare): round-trip precision.
std::string format_exact( double value );

// Planner Arena's planner label: the first "geometric_" or "control_" prefix removed.
std::string planner_label( std::string_view name );

// Column name as Planner Arena shows it: '_' replaced by a space.
std::string attribute_label( std::string_view column );

// Unit of a run or progress attribute guessed from its name ("s", "MB" or "").
std::string attribute_unit( std::string_view column );

}  // namespace benchlog::report::detail
