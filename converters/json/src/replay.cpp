// A document sent to a handler as parser events, and the database's column names.
#include "benchlog/json.hpp"

namespace benchlog {

void replay( const document& doc, handler& h, const std::string& name )
{
   h.on_begin( name, std::string_view() );
   h.on_preamble( doc.pre, doc.detected );
   std::vector< std::string_view > cells;
   std::vector< std::vector< std::string_view > > samples;
   for( const auto& p : doc.planners ) {
      h.on_planner_begin( p.header );
      for( std::size_t i = 0; i < p.runs.size(); ++i ) {
         const auto& r = p.runs[ i ];
         cells.assign( r.values.begin(), r.values.end() );
         run_view row;
         row.index = i;
         row.cells = &cells;
         row.trailing_separator = r.trailing_separator;
         row.pos = r.pos;
         h.on_run( row );
      }
      if( p.progress ) {
         h.on_progress_begin( p.progress->header );
         for( std::size_t i = 0; i < p.progress->runs.size(); ++i ) {
            const auto& r = p.progress->runs[ i ];
            samples.resize( r.samples.size() );
            for( std::size_t s = 0; s < r.samples.size(); ++s ) {
               samples[ s ].assign( r.samples[ s ].begin(), r.samples[ s ].end() );
            }
            progress_run_view row;
            row.index = i;
            row.samples = &samples;
            row.pos = r.pos;
            h.on_progress_run( row );
         }
      }
      h.on_planner_end( p.end_pos );
   }
   h.on_end( doc.lines );
}

// As ompl_benchmark_statistics: "_".join(words) for runs and progress.
std::string run_column_name( std::string_view name )
{
   std::string out;
   bool pending = false;
   for( char c : name ) {
      if( c == ' ' || c == '\t' ) {
         pending = !out.empty();
         continue;
      }
      if( pending ) {
         out += '_';
         pending = false;
      }
      out += c;
   }
   return out;
}

// As ompl_benchmark_statistics: "".join(words).replace("-", "_") for experiments.
std::string experiment_column_name( std::string_view name )
{
   std::string out;
   for( char c : name ) {
      if( c == ' ' || c == '\t' ) {
         continue;
      }
      out += c == '-' ? '_' : c;
   }
   return out;
}

}  // namespace benchlog
