// JSON Lines: one object per run (spec/json.md, "JSON Lines").
#include <algorithm>
#include <charconv>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <unordered_map>

#include "benchlog/detail/row_scan.hpp"
#include "benchlog/json.hpp"
#include "encode.hpp"

namespace benchlog::json {

using detail::output_buffer;

struct lines_writer::impl {
   impl( std::ostream& os, nonfinite_form f ) : out( os ), form( f ) {}

   output_buffer out;
   nonfinite_form form;
   std::int64_t experiment_id = 0;      // the 1-based index of the preamble, or set_experiment_id's
   std::optional< std::int64_t > next_experiment_id;
   std::size_t run_index = 0;           // of the run among its planner's in the experiment, from 0
   // Runs of each planner name so far in the experiment: a planner in two blocks numbers on.
   std::unordered_map< std::string, std::size_t > runs_of_planner;
   std::string experiment;
   std::size_t* planner_runs = nullptr;
   std::string_view input;              // as on_begin gave it
   std::string prefix;                  // {"experimentid":1,"experiment":"..","planner":"..","run":
   benchlog::detail::padded_texts keys; // ,"column":
   std::size_t keys_size = 0;           // their bytes
   std::vector< value_kind > kinds;
   std::vector< unsigned > copied;      // the number classes each column copies as they are
   std::vector< benchlog::detail::scanned_cell > cells;
   benchlog::detail::row_masks masks;   // of the row being scanned
};

lines_writer::lines_writer( std::ostream& out, nonfinite_form form ) : m( std::make_unique< impl >( out, form ) ) {}
lines_writer::~lines_writer() = default;

void lines_writer::on_begin( std::string_view /*name*/, std::string_view input )
{
   m->input = input;
}

void lines_writer::set_experiment_id( std::int64_t id )
{
   m->next_experiment_id = id;
}

void lines_writer::on_preamble( const preamble& pre, dialect /*detected*/ )
{
   m->experiment_id = m->next_experiment_id.value_or( m->experiment_id + 1 );
   m->next_experiment_id.reset();
   m->runs_of_planner.clear();
   m->planner_runs = nullptr;
   m->experiment = pre.experiment.value;
}

void lines_writer::on_planner_begin( const planner_header& header )
{
   // Pre-encode what every row of this planner repeats.
   std::ostringstream text;
   {
      output_buffer b( text );
      b.put( "{\"experimentid\":" );
      b.put( std::to_string( m->experiment_id ) );
      b.put( ",\"experiment\":" );
      detail::write_string( b, m->experiment );
      b.put( ",\"planner\":" );
      detail::write_string( b, header.name.value );
      b.put( ",\"run\":" );
   }
   m->prefix = text.str();   // the run index follows
   m->planner_runs = &m->runs_of_planner[ header.name.value ];   // stable across rehashing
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
      m->keys.add( key.str() );
      m->keys_size += key.str().size();
      m->kinds.push_back( kind_of_type( columns[ k ].type ) );
      m->copied.push_back( benchlog::detail::copied_classes( m->kinds.back() ) );
   }
   m->keys.seal();
}

void lines_writer::on_run( const run_view& row )
{
   using benchlog::detail::number_class;
   auto& out = m->out;
   auto& cells = m->cells;
   std::size_t text_size = 0;
   // Cells the writer scanned lie in the input, which may be read past them.
   const char* const readable = row.cells == nullptr ? benchlog::detail::readable_end( row.line, m->input ) : nullptr;
   benchlog::detail::cells_of_run( row, cells, m->masks, text_size, readable );
   const std::size_t n = std::min( cells.size(), m->keys.size() );
   // Room for what the loop copies without checks: prefix, keys, cells, ".0"
   // or "false", and the 16 bytes a move may write past a piece.
   const std::size_t room = m->prefix.size() + 20 + m->keys_size + 5 * n + 2 + text_size + 16;
   const std::size_t run = m->planner_runs != nullptr ? ( *m->planner_runs )++ : m->run_index++;
   out.reserve( room );
   // Plain pointers: the stores through w could alias a vector's own.
   const char* const key_bytes = m->keys.bytes();
   const auto* const key_spans = m->keys.spans();
   const auto* const cell_at = cells.data();
   const value_kind* const kinds = m->kinds.data();
   const unsigned* const copied = m->copied.data();
   const auto loop = [ & ]( auto whole_moves ) {
      char* w = benchlog::detail::copy_piece( out.cursor(), m->prefix );
      w = std::to_chars( w, w + 20, run ).ptr;
      for( std::size_t k = 0; k < n; ++k ) {
         w = benchlog::detail::copy_over( w, key_bytes + key_spans[ k ].first, key_spans[ k ].second );
         const auto& cell = cell_at[ k ];
         const value_kind kind = kinds[ k ];
         if( benchlog::detail::copied( copied[ k ], cell.kind ) ) {
            w = benchlog::detail::put_cell( w, cell, whole_moves );
            w = benchlog::detail::put_point_zero_if( w, ( kind == value_kind::real ) & ( cell.kind == number_class::integer ) );
            continue;
         }
         if( char* const next = detail::put_boolean( w, cell, kind ) ) {
            w = next;
            continue;
         }
         out.advance( w );
         detail::write_cell( out, cell.text(), kind, m->form );
         out.reserve( room );
         w = out.cursor();
      }
      w[ 0 ] = '}';
      w[ 1 ] = '\n';
      out.advance( w + 2 );
   };
   benchlog::detail::with_moves( row.line, readable, loop );
}

void lines_writer::on_end( const layout& /*lines*/ )
{
   m->out.drain();
}

}  // namespace benchlog::json
