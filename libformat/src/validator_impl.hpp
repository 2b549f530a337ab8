// The state of validator (validator.hpp) while it reads one log, and its checks.
// Its members are defined by responsibility: the diagnostics bookkeeping and the
// end of the log in validator.cpp, the preamble and planner headers in
// validator_headers.cpp, the run and progress rows in validator_rows.cpp.
#pragma once

#include "benchlog/validator.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cell_check.hpp"
#include "plain_rows.hpp"

namespace benchlog {

struct validator::impl {
   validate_options options;
   std::string_view input;
   validation_report report;
   dialect detected = dialect::unknown;

   std::map< std::string, std::size_t > enum_sizes;
   std::optional< std::uint64_t > declared_planners;
   position last_dot;

   // The planner being read.
   planner_header planner;
   std::vector< value_kind > kinds;
   std::vector< std::size_t > enum_size_of;   // per column, 0 = no enum
   std::optional< std::uint64_t > declared_runs;
   std::size_t rows = 0;
   position rows_end;   // where the run rows stopped
   bool in_progress = false;
   std::vector< value_kind > progress_kinds;
   std::optional< std::uint64_t > declared_progress_rows;
   std::size_t progress_rows = 0;
   std::optional< std::size_t > time_column;
   std::set< std::string_view > times;

   // The fast path (plain_rows.hpp, cell_check.hpp): the columns' rules, and
   // scratch space for the exact path when the parser did not split the row.
   detail::run_row_rules run_rules;
   detail::progress_row_rules progress_rules;
   static constexpr std::size_t max_plain_samples = 64;
   std::array< std::string_view, max_plain_samples > plain_times;
   std::vector< std::string_view > split_cells;
   std::vector< std::vector< std::string_view > > split_samples;

   // Repeated warnings of one column are reported once, with a count.
   struct repeat {
      std::size_t index;
      std::size_t more = 0;
   };
   std::map< std::pair< std::size_t, code >, repeat > repeats;

   // Diagnostics (validator.cpp). Each one's place in file order: its byte, or for a
   // note the byte of the error it explains (notes follow their error).
   std::vector< std::size_t > order_bytes;
   // While set, what add() is given is a note under the error at this byte: the
   // cells of a row with the wrong number of values (E207), which are in the wrong
   // columns and would otherwise each be an error of their own.
   std::optional< std::size_t > notes_under;
   // Planner names of the log so far: the line of the first block of that name
   // and its parameters, sorted (E218).
   struct seen_planner {
      std::size_t line;
      std::vector< std::pair< std::string, std::string > > parameters;
   };
   std::map< std::string, seen_planner > planners_seen;
   void add( code id, const position& pos, std::string message );
   void add_once_per_column( std::size_t column, code id, const position& pos, std::string message );
   void close_repeats();

   // How far the fast path may read from a row: to the end of the input when the
   // row is part of it (it is when the parser made it).
   const char* readable_end( std::string_view line ) const noexcept
   {
      const char* const end = line.data() + line.size();
      const char* const input_end = input.data() + input.size();
      return line.data() >= input.data() && end <= input_end ? input_end : end;
   }

   static position shifted( position p, std::size_t columns )
   {
      p.column += columns;
      p.byte += columns;
      return p;
   }

   // The preamble and the planner headers (validator_headers.cpp).
   std::optional< std::uint64_t > count_of( const count_line& c );
   void check_number( const text_line& t, const char* what, bool integer );
   void check_value( const std::string& value, const std::string& type, const position& pos, const std::string& name );
   void check_properties( const std::vector< property_decl >& properties, std::vector< value_kind >& out_kinds, bool progress );
   void on_preamble( const preamble& pre, dialect d );
   void on_planner_begin( const planner_header& h );

   // The run and progress rows (validator_rows.cpp). on_run and on_progress_run
   // are inline, as they were inside the class, for the per-row wrappers there.
   void cell_problem( std::size_t k, std::string_view cell, const run_view& row, detail::cell_check outcome );
   inline void on_run( const run_view& row );
   void check_run_cells( const run_view& row, const std::vector< std::string_view >& cells, bool trailing );
   void runs_ended( const position& where );
   void on_progress_begin( const progress_header& h );
   inline void on_progress_run( const progress_run_view& row );
   void check_progress_samples( const progress_run_view& row, const std::vector< std::vector< std::string_view > >& row_samples );
   void on_planner_end( const position& dot );

   // The end of the log (validator.cpp).
   void on_end( const layout& lines );
};

}  // namespace benchlog
