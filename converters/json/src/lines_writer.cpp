// JSON Lines: one object per run (spec/json.md, "JSON Lines").
#include <algorithm>
#include <ostream>
#include <sstream>
#include <string>

#include "benchlog/detail/row_scan.hpp"
#include "benchlog/json.hpp"
#include "encode.hpp"

namespace benchlog::json {

using detail::output_buffer;

struct lines_writer::impl {
   impl( std::ostream& os, nonfinite_form f ) : out( os ), form( f ) {}

   output_buffer out;
   nonfinite_form form;
   std::string experiment;
   std::string prefix;                  // {"experiment":"..","planner":".."
   std::vector< std::string > keys;     // ,"column":
   std::size_t keys_size = 0;           // their bytes
   std::vector< value_kind > kinds;
   std::vector< unsigned > copied;      // the number classes each column copies as they are
   std::vector< benchlog::detail::scanned_cell > cells;
   benchlog::detail::row_masks masks;   // of the row being scanned
};

lines_writer::lines_writer( std::ostream& out, nonfinite_form form ) : m( std::make_unique< impl >( out, form ) ) {}
lines_writer::~lines_writer() = default;

void lines_writer::on_preamble( const preamble& pre, dialect /*detected*/ )
{
   m->experiment = pre.experiment.value;
}

void lines_writer::on_planner_begin( const planner_header& header )
{
   // Pre-encode what every row of this planner repeats.
   std::ostringstream text;
   {
      output_buffer b( text );
      b.put( "{\"experiment\":" );
      detail::write_string( b, m->experiment );
      b.put( ",\"planner\":" );
      detail::write_string( b, header.name.value );
   }
   m->prefix = text.str();
   m->keys.clear();
   m->keys_size = 0;
   m->kinds.clear();
   m->copied.clear();
   // Column names; one listed twice becomes "<column> (2)" as in the document.
   std::vector< property_decl > columns = header.properties;
   for( auto& c : columns ) {
      c.name = run_column_name( c.name );
   }
   const auto names = detail::run_keys( columns );
   for( std::size_t k = 0; k < columns.size(); ++k ) {
      std::ostringstream key;
      {
         output_buffer b( key );
         b.put( ',' );
         detail::write_string( b, names[ k ] );
         b.put( ':' );
      }
      m->keys.push_back( key.str() );
      m->keys_size += m->keys.back().size();
      m->kinds.push_back( kind_of_type( columns[ k ].type ) );
      m->copied.push_back( benchlog::detail::copied_classes( m->kinds.back() ) );
   }
}

void lines_writer::on_run( const run_view& row )
{
   using benchlog::detail::number_class;
   auto& out = m->out;
   auto& cells = m->cells;
   std::size_t text_size = 0;
   benchlog::detail::cells_of_run( row, cells, m->masks, text_size );
   const std::size_t n = std::min( cells.size(), m->keys.size() );
   // Room for what the loop copies without checks: prefix, keys, cells and ".0".
   const std::size_t room = m->prefix.size() + m->keys_size + 3 * n + 2 + text_size;
   out.reserve( room );
   char* w = benchlog::detail::copy_piece( out.cursor(), m->prefix );
   for( std::size_t k = 0; k < n; ++k ) {
      w = benchlog::detail::copy_piece( w, m->keys[ k ] );
      const std::string_view text = cells[ k ].text();
      const value_kind kind = m->kinds[ k ];
      const number_class shape = cells[ k ].kind;
      if( benchlog::detail::copied( m->copied[ k ], shape ) ) {
         w = benchlog::detail::copy_piece( w, text );
         if( kind == value_kind::real && shape == number_class::integer ) {
            // Digits only would make readers type the column as integers.
            w[ 0 ] = '.';
            w[ 1 ] = '0';
            w += 2;
         }
         continue;
      }
      if( kind == value_kind::boolean && text.size() == 1 && ( text[ 0 ] == '0' || text[ 0 ] == '1' ) ) {
         w = benchlog::detail::copy_piece( w, text[ 0 ] == '1' ? std::string_view( "true" ) : std::string_view( "false" ) );
         continue;
      }
      out.advance( w );
      detail::write_cell( out, text, kind, m->form );
      out.reserve( room );
      w = out.cursor();
   }
   w[ 0 ] = '}';
   w[ 1 ] = '\n';
   out.advance( w + 2 );
}

void lines_writer::on_end( const layout& /*lines*/ )
{
   m->out.drain();
}

}  // namespace benchlog::json
