// Between the input handling (parser_input.cpp: files, streams, CR line ends)
// and the grammar run over a text (parser.cpp), without PEGTL types.
#pragma once

#include <string>
#include <string_view>

#include "benchlog/parser.hpp"

namespace benchlog::detail {

// Parses a whole log, held in memory, with the grammar; cr_copy says that `whole`
// is a copy whose lone CR line ends were made LF (layout::cr).
parse_result run_parser( std::string_view whole, const std::string& name, handler& h, const parse_options& options, bool cr_copy = false );

// An error diagnostic, with the source line when pos has one.
diagnostic make_diagnostic( code id, std::string message, const std::string& name, std::string_view input, const position& pos );

}  // namespace benchlog::detail
