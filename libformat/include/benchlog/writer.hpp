// The writer: emits a document in OMPL's layout. For a log written by OMPL,
// read then write reproduces the file byte for byte.
#pragma once

#include <iosfwd>
#include <string>

#include "benchlog/model.hpp"

namespace benchlog {

struct write_options {
   bool keep_layout = true;   // keep CRLF / missing final newline / rows without "; " as read
};

void write_log( const document& doc, std::ostream& out, const write_options& options = {} );
std::string to_log_string( const document& doc, const write_options& options = {} );

}  // namespace benchlog
