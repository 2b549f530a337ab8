// The writer: emits a document in OMPL's layout. For a log written by OMPL,
// read then write reproduces the file byte for byte.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>

#include "benchlog/model.hpp"
#include "benchlog/parser.hpp"

namespace benchlog {

struct write_options {
   bool keep_layout = true;   // keep CRLF / missing final newline / rows without "; " as read
};

void write_log( const document& doc, std::ostream& out, const write_options& options = {} );
std::string to_log_string( const document& doc, const write_options& options = {} );

// write_log from events (a database read by sqlite::document_reader, a replay): the
// same text with LF line ends, one row in memory. Needs cells (wants_cells()).
class log_events_writer : public handler {
public:
   explicit log_events_writer( std::ostream& out, const write_options& options = {} );
   ~log_events_writer() override;
   log_events_writer( const log_events_writer& ) = delete;
   log_events_writer& operator=( const log_events_writer& ) = delete;

   void on_preamble( const preamble& pre, dialect detected ) override;
   void on_planner_begin( const planner_header& header ) override;
   void on_run( const run_view& row ) override;
   void on_progress_begin( const progress_header& header ) override;
   void on_progress_run( const progress_run_view& row ) override;
   void on_planner_end( const position& dot ) override;
   void on_end( const layout& lines ) override;

private:
   struct impl;
   std::unique_ptr< impl > m;
};

}  // namespace benchlog
