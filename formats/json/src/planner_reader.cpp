// A planner of a benchlog JSON document (planner_reader.hpp).
#include "planner_reader.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "document_fields.hpp"
#include "encode.hpp"

namespace benchlog::json::detail {

planner planner_of( const node& p, const std::string& path )
{
   expect( p, node::kind::object, path );
   planner out;
   const node* layout = p.find( "layout" );
   if( layout != nullptr ) {
      expect( *layout, node::kind::object, child( path, "layout" ) );
   }
   const std::string layout_path = child( path, "layout" );
   auto& h = out.header;
   h.name.value = line_member( p, "name", path );
   const std::string common_path = child( path, "common_properties" );
   const node& common = expect( member( p, "common_properties", path ), node::kind::array, common_path );
   for( std::size_t k = 0; k < common.items.size(); ++k ) {
      const std::string at = child( common_path, k );
      const node& c = expect( common.items[ k ], node::kind::object, at );
      h.common.push_back( common_property{ line_member( c, "name", at ), line_member( c, "value", at ), {} } );
   }
   h.common_count = count_of( layout, "common_count", h.common.size(), "common properties", layout_path );
   h.properties = properties_of( member( p, "run_properties", path ), child( path, "run_properties" ) );
   h.property_count = count_of( layout, "property_count", h.properties.size(), "properties for each run", layout_path );
   std::vector< value_kind > kinds;
   for( const auto& d : h.properties ) {
      kinds.push_back( kind_of_type( d.type ) );
   }

   const std::vector< std::string > keys = run_keys( h.properties );
   // Texts recorded for single cells: (run, property index) -> text.
   std::map< std::pair< std::size_t, std::size_t >, const node* > texts;
   if( const node* rt = p.find( "run_text" ) ) {
      const std::string at = child( path, "run_text" );
      expect( *rt, node::kind::array, at );
      for( std::size_t k = 0; k < rt->items.size(); ++k ) {
         const std::string e = child( at, k );
         const node& entry = expect( rt->items[ k ], node::kind::array, e );
         if( entry.items.size() != 3 ) {
            fail( e, "expected [run, property index, text]" );
         }
         texts[ { index_of( entry.items[ 0 ], child( e, 0 ) ), index_of( entry.items[ 1 ], child( e, 1 ) ) } ] = &entry.items[ 2 ];
      }
   }

   const std::string runs_path = child( path, "runs" );
   const node& runs = expect( member( p, "runs", path ), node::kind::array, runs_path );
   out.runs.reserve( runs.items.size() );
   for( std::size_t r = 0; r < runs.items.size(); ++r ) {
      const std::string at = child( runs_path, r );
      const node& row = expect( runs.items[ r ], node::kind::object, at );
      run cells;
      cells.values.resize( h.properties.size() );
      std::size_t matched = 0;
      for( std::size_t k = 0; k < h.properties.size(); ++k ) {
         const auto& name = keys[ k ];
         // Rows are written in property order: try the same position first.
         const node* v = nullptr;
         if( k < row.members.size() && row.members[ k ].first == name ) {
            v = &row.members[ k ].second;
         }
         else {
            v = row.find( name );
         }
         if( v == nullptr ) {
            continue;   // an absent member is a missing value
         }
         ++matched;
         const auto t = texts.empty() ? texts.end() : texts.find( { r, k } );
         cells.values[ k ] = cell_text( *v, t == texts.end() ? nullptr : t->second, kinds[ k ], child( at, name ) );
         check_cell( cells.values[ k ], child( at, name ) );
      }
      if( matched != row.members.size() ) {
         for( const auto& [ name, value ] : row.members ) {
            const bool declared = std::find( keys.begin(), keys.end(), name ) != keys.end();
            if( !declared ) {
               fail( child( at, name ), "not a run property of this planner" );
            }
         }
         fail( at, "a property appears twice" );
      }
      out.runs.push_back( std::move( cells ) );
   }
   h.run_count = count_of( layout, "run_count", out.runs.size(), "runs", layout_path );
   if( layout != nullptr ) {
      if( const node* rows = layout->find( "rows_without_separator" ) ) {
         const std::string at = child( layout_path, "rows_without_separator" );
         expect( *rows, node::kind::array, at );
         for( std::size_t k = 0; k < rows->items.size(); ++k ) {
            const std::size_t r = index_of( rows->items[ k ], child( at, k ) );
            if( r >= out.runs.size() ) {
               fail( child( at, k ), "no such run" );
            }
            out.runs[ r ].trailing_separator = false;
         }
      }
   }

   if( const node* progress = p.find( "progress" ); progress != nullptr && progress->k != node::kind::null ) {
      const std::string at = child( path, "progress" );
      expect( *progress, node::kind::object, at );
      const node* playout = progress->find( "layout" );
      if( playout != nullptr ) {
         expect( *playout, node::kind::object, child( at, "layout" ) );
      }
      progress_block block;
      block.header.properties = properties_of( member( *progress, "properties", at ), child( at, "properties" ) );
      block.header.property_count = count_of( playout, "property_count", block.header.properties.size(), "progress properties for each run", child( at, "layout" ) );
      std::vector< value_kind > pkinds;
      for( const auto& d : block.header.properties ) {
         pkinds.push_back( kind_of_type( d.type ) );
      }
      std::map< std::tuple< std::size_t, std::size_t, std::size_t >, const node* > ptexts;
      if( const node* pt = progress->find( "text" ) ) {
         const std::string tp = child( at, "text" );
         expect( *pt, node::kind::array, tp );
         for( std::size_t k = 0; k < pt->items.size(); ++k ) {
            const std::string e = child( tp, k );
            const node& entry = expect( pt->items[ k ], node::kind::array, e );
            if( entry.items.size() != 4 ) {
               fail( e, "expected [run, sample, value, text]" );
            }
            ptexts[ { index_of( entry.items[ 0 ], child( e, 0 ) ), index_of( entry.items[ 1 ], child( e, 1 ) ), index_of( entry.items[ 2 ], child( e, 2 ) ) } ] = &entry.items[ 3 ];
         }
      }
      const std::string rp = child( at, "runs" );
      const node& pruns = expect( member( *progress, "runs", at ), node::kind::array, rp );
      for( std::size_t r = 0; r < pruns.items.size(); ++r ) {
         const std::string rpath = child( rp, r );
         const node& samples = expect( pruns.items[ r ], node::kind::array, rpath );
         progress_run pr;
         for( std::size_t s = 0; s < samples.items.size(); ++s ) {
            const std::string spath = child( rpath, s );
            const node& sample = expect( samples.items[ s ], node::kind::array, spath );
            progress_sample values;
            for( std::size_t v = 0; v < sample.items.size(); ++v ) {
               const auto t = ptexts.empty() ? ptexts.end() : ptexts.find( { r, s, v } );
               values.push_back( cell_text( sample.items[ v ], t == ptexts.end() ? nullptr : t->second, v < pkinds.size() ? pkinds[ v ] : value_kind::unknown, child( spath, v ) ) );
               check_progress_value( values.back(), child( spath, v ) );
            }
            pr.samples.push_back( std::move( values ) );
         }
         block.runs.push_back( std::move( pr ) );
      }
      block.header.run_count = count_of( playout, "run_count", block.runs.size(), "runs", child( at, "layout" ) );
      out.progress = std::move( block );
   }
   return out;
}

}  // namespace benchlog::json::detail
