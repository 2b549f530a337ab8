// The reference's way of reading text (ompl_benchmark_statistics in Python):
// str.split() and str.strip(), universal newlines, and its multi-line blocks.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/model.hpp"

namespace benchlog::storage::detail {

// Python's str.split() with no argument: the words between whitespace runs.
std::vector< std::string_view > py_split( std::string_view s );

// Python's str.strip() with no argument.
std::string_view py_strip( std::string_view s ) noexcept;

// Python reads logs with universal newlines: "\r\n" and a lone "\r" become "\n".
std::string universal_newlines( std::string_view s );

// The first `count` parts joined by `separator`.
std::string join( const std::vector< std::string_view >& parts, std::size_t count, std::string_view separator );

// The text after a keyword: whole (fix: the reference keeps the last word) but
// without surrounding blanks; the reference's last token when there is no text.
std::string whole_name( const text_line& t, std::string_view raw_line );

// The reference's multi-line read: lines after the opening line up to a line that
// starts with "|>>>". Returns false when there is none (the reference loops forever).
bool reference_block( std::string_view input, std::size_t& at, std::string& text );

// The byte after the end of the line at `at`.
std::size_t next_line( std::string_view input, std::size_t at ) noexcept;

}  // namespace benchlog::storage::detail
