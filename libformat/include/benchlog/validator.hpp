// The validator: checks the semantic rules of spec/format.md over the parser's
// events and reports every problem it finds, not only the first.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "benchlog/diagnostic.hpp"
#include "benchlog/parser.hpp"

namespace benchlog {

struct validate_options {
   bool strict = false;                      // warnings count as errors
   std::optional< dialect > force_dialect;
   std::size_t max_diagnostics = 1000;       // per file; more are counted, not stored
   limits max;
};

struct validation_report {
   std::string file;
   dialect detected = dialect::unknown;
   std::vector< diagnostic > diagnostics;    // in file order
   std::size_t errors = 0;
   std::size_t warnings = 0;
   std::size_t dropped = 0;                  // diagnostics beyond max_diagnostics
   std::size_t planners = 0;
   std::size_t runs = 0;
   bool valid() const noexcept { return errors == 0; }
   const diagnostic* first_error() const noexcept;
};

// A handler that checks events as they come; combine it with others through
// tee_handler to validate and consume a log in one pass.
class validator : public handler {
public:
   explicit validator( std::string file, validate_options options = {} );
   ~validator() override;

   bool wants_cells() const override { return false; }   // it scans the rows' bytes itself
   void on_begin( std::string_view name, std::string_view input ) override;
   void on_preamble( const preamble& pre, dialect detected ) override;
   void on_planner_begin( const planner_header& header ) override;
   void on_run( const run_view& row ) override;
   void on_progress_begin( const progress_header& header ) override;
   void on_progress_run( const progress_run_view& row ) override;
   void on_planner_end( const position& dot ) override;
   void on_end( const layout& lines ) override;

   // Adds the parser's own diagnostics (syntax, I/O) and closes the report.
   validation_report finish( const parse_result& parsed );

private:
   struct impl;
   std::unique_ptr< impl > m;
};

validation_report validate_file( const std::string& path, const validate_options& options = {} );
validation_report validate_stream( std::istream& in, const std::string& name, const validate_options& options = {} );
validation_report validate_string( std::string_view text, const std::string& name, const validate_options& options = {} );

}  // namespace benchlog
