// The JSON forms of a log (spec/json.md, schema spec/benchlog.schema.json):
// one document per log that holds everything the log holds, and JSON Lines with
// one object per run for streaming tools.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/columns.hpp"   // run_column_name, experiment_column_name
#include "benchlog/diagnostic.hpp"
#include "benchlog/model.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/value.hpp"

namespace benchlog::json {

// Version of the document layout, written as "format_version".
inline constexpr int format_version = 1;

// Writes the JSON document while the parser's events come (memory: the cell
// texts of one planner that need a "text" entry). Combine it with a validator
// through tee_handler; the document is complete after on_end().
class document_writer : public handler {
public:
   explicit document_writer( std::ostream& out );
   ~document_writer() override;
   document_writer( const document_writer& ) = delete;
   document_writer& operator=( const document_writer& ) = delete;

   // The writer splits the rows itself (libformat's row scanner, row_scan.hpp).
   bool wants_cells() const override { return false; }
   void on_begin( std::string_view name, std::string_view input ) override;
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

// JSON Lines: one object per run, {"experimentid", "experiment", "planner", "run", <run columns>},
// named as the database columns; bounded memory. NaN and +-infinity are null by
// default (`form`, benchlog/value.hpp: polars reads no other spelling as a number).
class lines_writer : public handler {
public:
   explicit lines_writer( std::ostream& out, nonfinite_form form = nonfinite_form::null );
   ~lines_writer() override;
   lines_writer( const lines_writer& ) = delete;
   lines_writer& operator=( const lines_writer& ) = delete;

   // The `experimentid` of the next experiment (a database's experiments.id); by
   // default the experiments are numbered 1, 2, ... in order.
   void set_experiment_id( std::int64_t id );

   bool wants_cells() const override { return false; }
   void on_begin( std::string_view name, std::string_view input ) override;
   void on_preamble( const preamble& pre, dialect detected ) override;
   void on_planner_begin( const planner_header& header ) override;
   void on_run( const run_view& row ) override;
   void on_end( const layout& lines ) override;

private:
   struct impl;
   std::unique_ptr< impl > m;
};

void write_document( const document& doc, std::ostream& out );
std::string to_json_string( const document& doc );

struct read_result {
   document doc;
   std::vector< diagnostic > diagnostics;   // errors only; empty when doc is complete
   bool ok() const noexcept { return diagnostics.empty(); }
};

// Reads a document written by document_writer (or by hand, following the schema).
read_result read_document( std::string_view text, const std::string& name );
// "-" reads standard input.
read_result read_document_file( const std::string& path );

// True when the first byte that is not white space (after a UTF-8 byte order mark) is '{'.
bool looks_like_json( std::string_view head ) noexcept;

}  // namespace benchlog::json

namespace benchlog {

// Sends a document to a handler as the parser would have (positions as stored,
// cells as views into the document); on_begin gets an empty input.
void replay( const document& doc, handler& h, const std::string& name = "-" );

}  // namespace benchlog
