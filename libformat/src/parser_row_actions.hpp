// The parser's actions for the rows of a planner, run and progress rows, one event
// per row (the hot path: a log has one per run), and the '.' that ends the planner.
#pragma once

#include <string_view>

#include "parser_state.hpp"

namespace benchlog::detail {

namespace {

template<>
struct action< g::run_measurement >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      run_view row;
      row.line = line_of( in );
      enforce_line_length( row.line, in, s );
      enforce( s.row_index < s.options.max.max_runs, in, "number of runs of one planner", s.options.max.max_runs );
      if( s.split_rows ) {
         row.trailing_separator = detail::split_run_row( row.line, s.cells, s.options.max.max_properties + 1 );
         row.cells = &s.cells;
      }
      row.index = s.row_index++;
      row.pos = position_of( in );
      s.out.on_run( row );
   }
};

template<>
struct action< g::progress_measurement >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      progress_run_view row;
      row.line = line_of( in );
      enforce_line_length( row.line, in, s );
      enforce( s.row_index < s.options.max.max_runs, in, "number of progress rows of one planner", s.options.max.max_runs );
      if( s.split_rows ) {
         s.sample_count = detail::split_progress_row( row.line, s.samples, s.options.max.max_progress_samples );
      }
      else if( row.line.size() >= s.options.max.max_progress_samples ) {
         // A shorter row cannot hold as many samples as the limit: no need to count.
         s.sample_count = detail::count_progress_samples( row.line, s.options.max.max_progress_samples );
      }
      else {
         s.sample_count = 0;
      }
      enforce( s.sample_count < s.options.max.max_progress_samples, in, "number of samples in one progress row", s.options.max.max_progress_samples );
      if( s.split_rows ) {
         // samples keeps its capacity across rows; only the first sample_count are this row's.
         s.samples.resize( s.sample_count );
         row.samples = &s.samples;
      }
      row.index = s.row_index++;
      row.pos = position_of( in );
      s.out.on_progress_run( row );
   }
};

template<>
struct action< g::planner_end >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.out.on_planner_end( position_of( in ) );
      s.where = section::after_planner;
   }
};

}  // namespace

}  // namespace benchlog::detail
