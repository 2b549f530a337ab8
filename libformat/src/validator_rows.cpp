// The validator's checks of the run and progress rows: the one-pass fast path
// of cell_check.hpp for each row, and the exact path with every diagnostic when
// it finds something unusual. validator::on_run and on_progress_run are here, next
// to what they call, so that the call per row is inlined.
#include <algorithm>

#include <fmt/format.h>

#include "benchlog/value.hpp"
#include "text.hpp"
#include "validator_impl.hpp"

namespace benchlog {

namespace {

using detail::all_digits;
using detail::cell_check;
using detail::check_cell;
using detail::plain_decimal;

}  // namespace

void validator::impl::cell_problem( std::size_t k, std::string_view cell, const run_view& row, cell_check outcome )
{
   const position at = shifted( row.pos, std::size_t( cell.data() - row.line.data() ) );
   const auto& p = planner.properties[ k ];
   switch( outcome ) {
      case cell_check::ok:
         return;
      case cell_check::nonstandard:
         if( kinds[ k ] == value_kind::boolean ) {
            add_once_per_column( k, code::boolean_words, at, fmt::format( "BOOLEAN '{}' is written '{}'", p.name, cell ) );
         }
         else {
            add_once_per_column( k, code::nonfinite_spelling, at, fmt::format( "'{}' of '{}' is stored as text by the reference reader", cell, p.name ) );
         }
         return;
      case cell_check::comma:
         add_once_per_column( k, code::comma_decimal, at, fmt::format( "'{}' of '{}' uses a decimal comma", cell, p.name ) );
         return;
      case cell_check::sentinel:
         add_once_per_column( k, code::sentinel_value, at, fmt::format( "'{}' of '{}' is DBL_MAX, a stand-in for no value", cell, p.name ) );
         return;
      case cell_check::bad:
         break;
   }
   switch( kinds[ k ] ) {
      case value_kind::boolean:
         add( code::not_boolean, at, fmt::format( "'{}' is not a BOOLEAN (0 or 1) for '{}'", cell, p.name ) );
         break;
      case value_kind::integer:
         add( code::not_integer, at, fmt::format( "'{}' is not an integer for '{}'", cell, p.name ) );
         break;
      case value_kind::enum_index:
         if( all_digits( cell ) ) {
            add( code::enum_out_of_range, at, fmt::format( "'{}' of '{}' is outside its enum of {} values", cell, p.name, enum_size_of[ k ] ) );
         }
         else {
            add( code::not_integer, at, fmt::format( "'{}' is not an ENUM index for '{}'", cell, p.name ) );
         }
         break;
      default:
         add( code::not_real, at, fmt::format( "'{}' is not a number for '{}'", cell, p.name ) );
         break;
   }
}

void validator::impl::on_run( const run_view& row )
{
   ++rows;
   ++report.runs;
   if( declared_runs && rows > *declared_runs ) {
      // Rows beyond the count are not checked: either the count is wrong or the
      // '.' that ends the planner is missing, and then they are the next planner's
      // lines, each of which would give errors of its own.
      if( rows == *declared_runs + 1 ) {
         // One cell or none, and no ';' at all: the same as no ';' at all.
         const bool not_a_row = row.line.find( ';' ) == std::string_view::npos;
         add( code::run_count_mismatch, row.pos, fmt::format( "more run rows than the {} declared for planner '{}'{}", *declared_runs, planner.name.value, not_a_row ? " (is the '.' that ends the planner missing?)" : "" ) );
      }
      return;
   }
   if( detail::plain_run_row_masked( row.line, readable_end( row.line ), run_rules ) ) {
      return;
   }
   bool trailing = row.trailing_separator;
   if( row.cells == nullptr ) {
      trailing = detail::split_run_row( row.line, split_cells, options.max.max_properties + 1 );
   }
   check_run_cells( row, row.cells != nullptr ? *row.cells : split_cells, trailing );
}

// The exact path: every diagnostic of a run row.
void validator::impl::check_run_cells( const run_view& row, const std::vector< std::string_view >& cells, bool trailing )
{
   if( !trailing ) {
      add_once_per_column( kinds.size() + 1, code::no_trailing_separator, shifted( row.pos, row.line.size() ), "the row does not end with '; ' (the reference reader loses its last value)" );
   }
   if( cells.size() != kinds.size() ) {
      const position at = cells.size() > kinds.size() ? shifted( row.pos, std::size_t( cells[ kinds.size() ].data() - row.line.data() ) ) : shifted( row.pos, row.line.size() );
      add( code::cell_count_mismatch, at, fmt::format( "the row has {} values, expected {} (one per run property)", cells.size(), kinds.size() ) );
      // What the cells then show is in the wrong columns after the missing or extra value: notes.
      notes_under = at.byte;
   }
   const std::size_t n = std::min( cells.size(), kinds.size() );
   for( std::size_t k = 0; k < n; ++k ) {
      const std::string_view cell = cells[ k ];
      if( kinds[ k ] == value_kind::real && plain_decimal( cell ) ) {
         continue;
      }
      const cell_check outcome = check_cell( cell, kinds[ k ], enum_size_of[ k ] );
      if( outcome != cell_check::ok ) {
         cell_problem( k, cell, row, outcome );
      }
   }
   notes_under.reset();
}

void validator::impl::runs_ended( const position& where )
{
   if( declared_runs && rows < *declared_runs ) {
      add( code::run_count_mismatch, where, fmt::format( "expected {} run rows for planner '{}', found {}", *declared_runs, planner.name.value, rows ) );
   }
}

void validator::impl::on_progress_begin( const progress_header& h )
{
   runs_ended( h.property_count.pos );
   in_progress = true;
   if( const auto n = count_of( h.property_count ) ) {
      if( *n > h.properties.size() ) {
         add( code::progress_property_count_mismatch, h.run_count.pos, fmt::format( "expected {} progress properties, found {}", *n, h.properties.size() ) );
      }
      else if( *n < h.properties.size() ) {
         add( code::progress_property_count_mismatch, h.properties[ *n ].pos, fmt::format( "more progress properties than the {} declared", *n ) );
      }
   }
   check_properties( h.properties, progress_kinds, true );
   time_column.reset();
   for( std::size_t k = 0; k < h.properties.size(); ++k ) {
      if( h.properties[ k ].name == "time" ) {
         time_column = k;
      }
   }
   std::vector< detail::column_rule > columns;
   for( const value_kind kind : progress_kinds ) {
      columns.push_back( detail::column_rule{ kind == value_kind::unknown ? value_kind::text : kind, 0 } );
   }
   progress_rules = detail::make_progress_row_rules( std::move( columns ), time_column.value_or( progress_kinds.size() ) );
   if( !time_column ) {
      add( code::progress_without_time, h.property_count.pos, "the progress properties have no 'time REAL': the progress table's key needs it" );
   }
   declared_progress_rows = count_of( h.run_count );
   // Against the declared runs when there were more rows (E206 said so already).
   const std::size_t runs_here = declared_runs && rows > *declared_runs ? *declared_runs : rows;
   if( declared_progress_rows && *declared_progress_rows != runs_here ) {
      add( code::progress_run_count_mismatch, h.run_count.pos, fmt::format( "{} progress rows declared for {} runs", *declared_progress_rows, runs_here ) );
   }
   progress_rows = 0;
}

void validator::impl::on_progress_run( const progress_run_view& row )
{
   ++progress_rows;
   if( declared_progress_rows && progress_rows == *declared_progress_rows + 1 ) {
      add( code::progress_run_count_mismatch, row.pos, fmt::format( "more progress rows than the {} declared", *declared_progress_rows ) );
   }
   if( detail::plain_progress_row_masked( row.line, readable_end( row.line ), progress_rules, plain_times.data(), plain_times.size() ) ) {
      return;
   }
   if( row.samples == nullptr ) {
      split_samples.resize( detail::split_progress_row( row.line, split_samples, options.max.max_progress_samples ) );
   }
   check_progress_samples( row, row.samples != nullptr ? *row.samples : split_samples );
}

// The exact path: every diagnostic of a progress row.
void validator::impl::check_progress_samples( const progress_run_view& row, const std::vector< std::vector< std::string_view > >& row_samples )
{
   times.clear();
   const std::size_t base = kinds.size() + 2;   // repeat keys apart from the run columns
   for( const auto& sample : row_samples ) {
      const std::size_t offset = sample.empty() ? 0 : std::size_t( sample.front().data() - row.line.data() );
      if( sample.size() != progress_kinds.size() ) {
         add( code::progress_value_count_mismatch, shifted( row.pos, offset ), fmt::format( "the progress sample has {} values, expected {}", sample.size(), progress_kinds.size() ) );
         continue;
      }
      for( std::size_t k = 0; k < sample.size(); ++k ) {
         const auto kind = progress_kinds[ k ] == value_kind::unknown ? value_kind::text : progress_kinds[ k ];
         const cell_check outcome = check_cell( sample[ k ], kind, 0 );
         if( outcome == cell_check::bad ) {
            add( code::bad_progress_value, shifted( row.pos, std::size_t( sample[ k ].data() - row.line.data() ) ), fmt::format( "'{}' is not a valid {} value", sample[ k ], kind == value_kind::boolean ? "BOOLEAN" : ( kind == value_kind::real ? "REAL" : "INTEGER" ) ) );
         }
         else if( outcome == cell_check::nonstandard || outcome == cell_check::comma ) {
            add_once_per_column( base + k, outcome == cell_check::comma ? code::comma_decimal : code::nonfinite_spelling, shifted( row.pos, std::size_t( sample[ k ].data() - row.line.data() ) ), fmt::format( "progress value '{}' is stored as text by the reference reader", sample[ k ] ) );
         }
      }
      if( time_column && !times.insert( sample[ *time_column ] ).second ) {
         add_once_per_column( base + progress_kinds.size(), code::duplicate_progress_time, shifted( row.pos, offset ), fmt::format( "a second progress sample at time {} in this run (the database keeps the first)", sample[ *time_column ] ) );
      }
   }
}

void validator::impl::on_planner_end( const position& dot )
{
   if( in_progress ) {
      if( declared_progress_rows && progress_rows < *declared_progress_rows ) {
         add( code::progress_run_count_mismatch, dot, fmt::format( "expected {} progress rows, found {}", *declared_progress_rows, progress_rows ) );
      }
   }
   else {
      runs_ended( dot );
   }
   close_repeats();
   last_dot = dot;
}

void validator::on_run( const run_view& row )
{
   m->on_run( row );
}
void validator::on_progress_run( const progress_run_view& row )
{
   m->on_progress_run( row );
}

}  // namespace benchlog
