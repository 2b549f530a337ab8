// The streaming parser: reads a log of any size in bounded memory and reports it
// as events. The input is memory-mapped (standard input is spooled to an unlinked
// temporary file first), so the heap holds one line's worth of cells at a time.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/diagnostic.hpp"
#include "benchlog/limits.hpp"
#include "benchlog/model.hpp"

namespace benchlog {

// A run row. Views point into the input and are valid during the call only.
struct run_view {
   std::size_t index = 0;                      // 0-based within its planner
   std::string_view line;                      // the row without its line end
   const std::vector< std::string_view >* cells = nullptr;   // null when no handler wants_cells()
   bool trailing_separator = true;             // row ended with "; " (set with cells)
   position pos;                               // of the row's first byte
};

// A progress row: one run's samples, each a list of values.
struct progress_run_view {
   std::size_t index = 0;
   std::string_view line;
   const std::vector< std::vector< std::string_view > >* samples = nullptr;   // null when no handler wants_cells()
   position pos;
};

// Receives the events of one log, in file order. Every callback has a default
// that does nothing, so a handler overrides only what it needs.
class handler {
public:
   virtual ~handler() = default;
   // False when the handler reads only the rows' line text: the parser then skips
   // splitting rows into cells (the validator scans the bytes itself).
   virtual bool wants_cells() const { return true; }
   // The whole input (memory-mapped); lets a handler quote source lines.
   virtual void on_begin( std::string_view /*name*/, std::string_view /*input*/ ) {}
   virtual void on_preamble( const preamble& /*pre*/, dialect /*detected*/ ) {}
   virtual void on_planner_begin( const planner_header& /*header*/ ) {}
   virtual void on_run( const run_view& /*row*/ ) {}
   virtual void on_progress_begin( const progress_header& /*header*/ ) {}
   virtual void on_progress_run( const progress_run_view& /*row*/ ) {}
   virtual void on_planner_end( const position& /*dot*/ ) {}
   // Called after a complete parse (not after a syntax error).
   virtual void on_end( const layout& /*lines*/ ) {}
};

// Forwards every event to several handlers in turn.
class tee_handler : public handler {
public:
   explicit tee_handler( std::vector< handler* > targets ) : m_targets( std::move( targets ) ) {}
   bool wants_cells() const override;
   void on_begin( std::string_view name, std::string_view input ) override;
   void on_preamble( const preamble& pre, dialect detected ) override;
   void on_planner_begin( const planner_header& header ) override;
   void on_run( const run_view& row ) override;
   void on_progress_begin( const progress_header& header ) override;
   void on_progress_run( const progress_run_view& row ) override;
   void on_planner_end( const position& dot ) override;
   void on_end( const layout& lines ) override;

private:
   std::vector< handler* > m_targets;
};

struct parse_options {
   std::optional< dialect > force_dialect;   // skip detection
   limits max;
};

struct parse_result {
   bool ok = false;                       // no syntax error and no I/O error
   dialect detected = dialect::unknown;
   std::vector< diagnostic > diagnostics; // syntax and I/O errors (at most one)
};

// `name` is how diagnostics name the input ("-" reads standard input).
parse_result parse_file( const std::string& path, handler& h, const parse_options& options = {} );
parse_result parse_stream( std::istream& in, const std::string& name, handler& h, const parse_options& options = {} );
parse_result parse_string( std::string_view text, const std::string& name, handler& h, const parse_options& options = {} );

// Dialect detection from the preamble alone (spec/format.md, "Dialects").
dialect detect_dialect( const preamble& pre ) noexcept;

}  // namespace benchlog
