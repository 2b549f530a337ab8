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

}  // namespace benchlog
