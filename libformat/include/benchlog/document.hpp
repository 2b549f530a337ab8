// Whole-document reading, for the writer, converters and tests. Holds the log in
// memory; use the streaming parser (parser.hpp) for logs of unbounded size.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include "benchlog/model.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/validator.hpp"

namespace benchlog {

// Builds a document from the parser's events.
class document_builder : public handler {
public:
   void on_preamble( const preamble& pre, dialect detected ) override;
   void on_planner_begin( const planner_header& header ) override;
   void on_run( const run_view& row ) override;
   void on_progress_begin( const progress_header& header ) override;
   void on_progress_run( const progress_run_view& row ) override;
   void on_planner_end( const position& dot ) override;
   void on_end( const layout& lines ) override;

   document& result() noexcept { return m_doc; }

private:
   document m_doc;
};

struct read_result {
   document doc;
   validation_report report;   // syntax and semantic diagnostics
   bool parsed = false;        // the document is complete (no syntax or I/O error)
};

read_result read_file( const std::string& path, const validate_options& options = {} );
read_result read_stream( std::istream& in, const std::string& name, const validate_options& options = {} );
read_result read_string( std::string_view text, const std::string& name, const validate_options& options = {} );

}  // namespace benchlog
