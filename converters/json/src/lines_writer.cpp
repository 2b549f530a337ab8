// JSON Lines: one object per run (spec/json.md, "JSON Lines").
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
   std::vector< value_kind > kinds;
   std::vector< benchlog::detail::scanned_cell > cells;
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
   m->kinds.clear();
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
      m->kinds.push_back( kind_of_type( columns[ k ].type ) );
   }
}

void lines_writer::on_run( const run_view& row )
{
   using benchlog::detail::number_class;
   auto& out = m->out;
   auto& cells = m->cells;
   if( row.cells != nullptr ) {
      cells.clear();
      for( const std::string_view c : *row.cells ) {
         cells.push_back( benchlog::detail::classify( c ) );
      }
   }
   else {
      benchlog::detail::scan_run_row( row.line, cells );
   }
   out.put( m->prefix );
   for( std::size_t k = 0; k < cells.size() && k < m->keys.size(); ++k ) {
      out.put( m->keys[ k ] );
      const std::string_view text = cells[ k ].text();
      const value_kind kind = m->kinds[ k ];
      const number_class shape = cells[ k ].kind;
      if( kind == value_kind::real && shape != number_class::other ) {
         out.put( text );
         if( shape == number_class::integer ) {
            // Digits only would make readers type the column as integers.
            out.put( ".0" );
         }
         continue;
      }
      if( ( kind == value_kind::integer || kind == value_kind::enum_index ) && shape == number_class::integer ) {
         out.put( text );
         continue;
      }
      detail::write_cell( out, text, kind, m->form );
   }
   out.put( "}\n" );
}

void lines_writer::on_end( const layout& /*lines*/ )
{
   m->out.drain();
}

}  // namespace benchlog::json
