// The JSON document of a log, written while the log is parsed (spec/json.md).
#include <optional>
#include <ostream>
#include <sstream>
#include <tuple>

#include "benchlog/detail/row_scan.hpp"
#include "benchlog/json.hpp"
#include "benchlog/value.hpp"
#include "encode.hpp"

namespace benchlog::json {

using detail::output_buffer;
using detail::write_cell;
using detail::write_string;

namespace {

// The words OMPL writes after each count; a count line is recorded in "layout"
// only when it differs from "<size> <words>".
constexpr std::string_view experiment_property_words = "experiment properties";
constexpr std::string_view planner_words = "planners";
constexpr std::string_view common_words = "common properties";
constexpr std::string_view run_property_words = "properties for each run";
constexpr std::string_view run_words = "runs";
constexpr std::string_view progress_property_words = "progress properties for each run";

std::string_view enum_words( std::size_t n ) noexcept
{
   return n == 1 ? "enum type" : "enum types";
}

bool canonical( const count_line& c, std::size_t size, std::string_view words )
{
   return c.words == words && c.count == std::to_string( size );
}

std::string line_of( const count_line& c )
{
   return c.count + ' ' + c.words;
}

// Members of a JSON object, with the commas between them.
class object_writer {
public:
   explicit object_writer( output_buffer& out ) : m_out( out ) { m_out.put( '{' ); }
   void key( std::string_view k )
   {
      if( !m_first ) {
         m_out.put( ',' );
      }
      m_first = false;
      write_string( m_out, k );
      m_out.put( ':' );
   }
   void string( std::string_view k, std::string_view v )
   {
      key( k );
      write_string( m_out, v );
   }
   void close() { m_out.put( '}' ); }
   bool empty() const noexcept { return m_first; }

private:
   output_buffer& m_out;
   bool m_first = true;
};

void write_properties( output_buffer& out, const std::vector< property_decl >& properties )
{
   out.put( '[' );
   for( std::size_t k = 0; k < properties.size(); ++k ) {
      if( k > 0 ) {
         out.put( ',' );
      }
      object_writer o( out );
      o.string( "name", properties[ k ].name );
      o.key( "type" );
      if( properties[ k ].type.empty() ) {
         out.put( "null" );
      }
      else {
         write_string( out, properties[ k ].type );
      }
      o.close();
   }
   out.put( ']' );
}

}  // namespace

struct document_writer::impl {
   explicit impl( std::ostream& os ) : out( os ) {}

   output_buffer out;
   std::vector< std::pair< std::string, std::string > > top_layout;   // count lines, written at the end
   std::optional< count_line > planner_count;
   std::size_t planners = 0;

   // The planner being written.
   std::vector< value_kind > run_kinds;
   std::vector< unsigned > run_copied;   // the number classes each property copies as they are
   std::vector< std::string > run_keys;
   std::string_view input;                     // as on_begin gave it
   benchlog::detail::padded_texts encoded_keys;   // ,"<key>": of each run property
   std::size_t keys_size = 0;                  // their bytes
   std::vector< benchlog::detail::scanned_cell > cells;
   benchlog::detail::row_masks masks;   // of the row being scanned
   benchlog::detail::progress_cells samples;
   planner_header header_copy;
   std::vector< std::tuple< std::size_t, std::size_t, std::string > > run_text;   // run, property, text
   std::vector< std::size_t > rows_without_separator;
   std::size_t runs = 0;
   bool in_progress = false;
   progress_header progress_copy;
   std::vector< value_kind > progress_kinds;
   std::vector< std::tuple< std::size_t, std::size_t, std::size_t, std::string > > progress_text;   // run, sample, value, text
   std::size_t progress_runs = 0;

   void typed_number( object_writer& o, std::vector< std::pair< std::string, std::string > >& texts, std::string_view key, const std::optional< text_line >& line, value_kind kind )
   {
      o.key( key );
      if( !line ) {
         out.put( "null" );
         return;
      }
      if( write_cell( out, line->value, kind ) ) {
         texts.emplace_back( std::string( key ), line->value );
      }
   }

   void close_runs()
   {
      out.put( ']' );
      if( !run_text.empty() ) {
         out.put( ",\"run_text\":[" );
         for( std::size_t k = 0; k < run_text.size(); ++k ) {
            const auto& [ run, property, text ] = run_text[ k ];
            if( k > 0 ) {
               out.put( ',' );
            }
            out.put( '[' );
            out.put( std::to_string( run ) );
            out.put( ',' );
            out.put( std::to_string( property ) );
            out.put( ',' );
            write_string( out, text );
            out.put( ']' );
         }
         out.put( ']' );
         run_text.clear();
      }
   }

   void close_progress()
   {
      out.put( ']' );
      if( !progress_text.empty() ) {
         out.put( ",\"text\":[" );
         for( std::size_t k = 0; k < progress_text.size(); ++k ) {
            const auto& [ run, sample, value, text ] = progress_text[ k ];
            if( k > 0 ) {
               out.put( ',' );
            }
            out.put( '[' );
            out.put( std::to_string( run ) );
            out.put( ',' );
            out.put( std::to_string( sample ) );
            out.put( ',' );
            out.put( std::to_string( value ) );
            out.put( ',' );
            write_string( out, text );
            out.put( ']' );
         }
         out.put( ']' );
         progress_text.clear();
      }
      std::vector< std::pair< std::string_view, std::string > > layout;
      if( !canonical( progress_copy.property_count, progress_copy.properties.size(), progress_property_words ) ) {
         layout.emplace_back( "property_count", line_of( progress_copy.property_count ) );
      }
      if( !canonical( progress_copy.run_count, progress_runs, run_words ) ) {
         layout.emplace_back( "run_count", line_of( progress_copy.run_count ) );
      }
      if( !layout.empty() ) {
         out.put( ",\"layout\":" );
         object_writer o( out );
         for( const auto& [ k, v ] : layout ) {
            o.string( k, v );
         }
         o.close();
      }
      out.put( '}' );
   }
};

document_writer::document_writer( std::ostream& out ) : m( std::make_unique< impl >( out ) ) {}
document_writer::~document_writer() = default;

void document_writer::on_preamble( const preamble& pre, dialect detected )
{
   auto& out = m->out;
   object_writer o( out );
   o.string( "format", "benchlog" );
   o.key( "format_version" );
   out.put( std::to_string( format_version ) );
   o.string( "dialect", to_string( detected ) );
   o.key( "library" );
   if( pre.library ) {
      write_string( out, pre.library->value );
   }
   else {
      out.put( "null" );
   }
   o.key( "version" );
   if( pre.version ) {
      write_string( out, pre.version->value );
   }
   else {
      out.put( "null" );
   }
   if( !pre.metadata.empty() ) {
      o.key( "metadata" );
      out.put( '[' );
      for( std::size_t k = 0; k < pre.metadata.size(); ++k ) {
         if( k > 0 ) {
            out.put( ',' );
         }
         write_string( out, pre.metadata[ k ].text );
      }
      out.put( ']' );
   }
   o.string( "experiment", pre.experiment.value );
   o.key( "experiment_properties" );
   if( !pre.experiment_property_count ) {
      out.put( "null" );
   }
   else {
      out.put( '[' );
      for( std::size_t k = 0; k < pre.experiment_properties.size(); ++k ) {
         const auto& p = pre.experiment_properties[ k ];
         if( k > 0 ) {
            out.put( ',' );
         }
         object_writer e( out );
         e.string( "name", p.name );
         e.key( "type" );
         if( p.type.empty() ) {
            out.put( "null" );
         }
         else {
            write_string( out, p.type );
         }
         e.key( "value" );
         if( write_cell( out, p.value, kind_of_type( p.type ) ) ) {
            e.string( "text", p.value );
         }
         e.close();
      }
      out.put( ']' );
      if( !canonical( *pre.experiment_property_count, pre.experiment_properties.size(), experiment_property_words ) ) {
         m->top_layout.emplace_back( "experiment_property_count", line_of( *pre.experiment_property_count ) );
      }
   }
   o.string( "hostname", pre.hostname.value );
   o.string( "date", pre.date.value );
   if( pre.goal_name ) {
      o.string( "goal_name", pre.goal_name->value );
   }
   if( pre.start_name ) {
      o.string( "start_name", pre.start_name->value );
   }
   o.key( "setup" );
   if( pre.setup ) {
      write_string( out, pre.setup->text );
   }
   else {
      out.put( "null" );
   }
   o.key( "cpuinfo" );
   if( pre.cpuinfo ) {
      write_string( out, pre.cpuinfo->text );
   }
   else {
      out.put( "null" );
   }
   o.key( "seed" );
   if( pre.seed ) {
      write_string( out, pre.seed->value );
   }
   else {
      out.put( "null" );
   }
   std::vector< std::pair< std::string, std::string > > texts;
   m->typed_number( o, texts, "time_limit", pre.time_limit, value_kind::real );
   m->typed_number( o, texts, "memory_limit", pre.memory_limit, value_kind::real );
   m->typed_number( o, texts, "run_count", pre.run_count, value_kind::integer );
   m->typed_number( o, texts, "total_time", pre.total_time, value_kind::real );
   o.key( "enums" );
   if( !pre.enum_count ) {
      out.put( "null" );
   }
   else {
      out.put( '[' );
      for( std::size_t k = 0; k < pre.enums.size(); ++k ) {
         if( k > 0 ) {
            out.put( ',' );
         }
         object_writer e( out );
         e.string( "name", pre.enums[ k ].name );
         e.key( "values" );
         out.put( '[' );
         for( std::size_t v = 0; v < pre.enums[ k ].values.size(); ++v ) {
            if( v > 0 ) {
               out.put( ',' );
            }
            write_string( out, pre.enums[ k ].values[ v ] );
         }
         out.put( ']' );
         e.close();
      }
      out.put( ']' );
      if( !canonical( *pre.enum_count, pre.enums.size(), enum_words( pre.enums.size() ) ) ) {
         m->top_layout.emplace_back( "enum_count", line_of( *pre.enum_count ) );
      }
   }
   if( !texts.empty() ) {
      o.key( "text" );
      object_writer t( out );
      for( const auto& [ k, v ] : texts ) {
         t.string( k, v );
      }
      t.close();
   }
   m->planner_count = pre.planner_count;
   o.key( "planners" );
   out.put( '[' );
   // The object stays open: planners follow, then "layout" and '}' in on_end.
}

void document_writer::on_planner_begin( const planner_header& header )
{
   auto& out = m->out;
   if( m->planners++ > 0 ) {
      out.put( ',' );
   }
   m->header_copy = header;
   m->runs = 0;
   m->progress_runs = 0;
   m->in_progress = false;
   m->rows_without_separator.clear();
   m->run_kinds.clear();
   m->run_copied.clear();
   for( const auto& p : header.properties ) {
      m->run_kinds.push_back( kind_of_type( p.type ) );
      m->run_copied.push_back( benchlog::detail::copied_classes( m->run_kinds.back() ) );
   }
   m->run_keys = detail::run_keys( header.properties );
   m->encoded_keys.clear();
   m->keys_size = 0;
   for( const auto& key : m->run_keys ) {
      std::ostringstream text;
      {
         output_buffer b( text, 64 );
         b.put( ',' );
         write_string( b, key );
         b.put( ':' );
      }
      m->encoded_keys.add( text.str() );
      m->keys_size += text.str().size();
   }
   m->encoded_keys.seal();
   object_writer o( out );
   o.string( "name", header.name.value );
   o.key( "common_properties" );
   out.put( '[' );
   for( std::size_t k = 0; k < header.common.size(); ++k ) {
      if( k > 0 ) {
         out.put( ',' );
      }
      object_writer c( out );
      c.string( "name", header.common[ k ].name );
      c.string( "value", header.common[ k ].value );
      c.close();
   }
   out.put( ']' );
   o.key( "run_properties" );
   write_properties( out, header.properties );
   o.key( "runs" );
   out.put( '[' );
}

void document_writer::on_begin( std::string_view /*name*/, std::string_view input )
{
   m->input = input;
}

void document_writer::on_run( const run_view& row )
{
   auto& out = m->out;
   if( m->runs > 0 ) {
      out.put( ',' );
   }
   auto& cells = m->cells;
   std::size_t text_size = 0;
   // Cells the writer scanned lie in the input, which may be read past them.
   const char* const readable = row.cells == nullptr ? benchlog::detail::readable_end( row.line, m->input ) : nullptr;
   const bool trailing = benchlog::detail::cells_of_run( row, cells, m->masks, text_size, readable );
   const auto& keys = m->encoded_keys;
   // Room for what the loop copies without checks: keys, cells, "false" for a
   // 0, and the 16 bytes a move may write past a piece.
   const std::size_t room = 2 + m->keys_size + 8 * cells.size() + text_size + 16;
   out.reserve( room );
   // Plain pointers: the stores through w could alias a vector's own.
   const char* const key_bytes = keys.bytes();
   const auto* const key_spans = keys.spans();
   const std::size_t key_count = keys.size();
   const auto* const cell_at = cells.data();
   const std::size_t cell_count = cells.size();
   const value_kind* const kinds = m->run_kinds.data();
   const unsigned* const copied = m->run_copied.data();
   const auto loop = [ & ]( auto whole_moves ) {
      char* w = out.cursor();
      *w++ = '{';
      for( std::size_t k = 0; k < cell_count; ++k ) {
         const auto& cell = cell_at[ k ];
         if( k < key_count ) {
            const std::size_t first = k == 0 ? 1 : 0;   // the first key has no ','
            w = benchlog::detail::copy_over( w, key_bytes + key_spans[ k ].first + first, key_spans[ k ].second - first );
         }
         else {
            // More cells than properties (an invalid log): numbered keys keep them.
            out.advance( w );
            if( k > 0 ) {
               out.put( ',' );
            }
            write_string( out, "#" + std::to_string( k ) );
            out.put( ':' );
            write_cell( out, cell.text(), value_kind::unknown );
            out.reserve( room );
            w = out.cursor();
            continue;
         }
         const value_kind kind = kinds[ k ];
         // The numbers and booleans write_cell writes without scanning them again.
         if( benchlog::detail::copied( copied[ k ], cell.kind ) ) {
            w = benchlog::detail::put_cell( w, cell, whole_moves );
            if( kind == value_kind::real && cell.long_digits ) {
               m->run_text.emplace_back( m->runs, k, std::string( cell.text() ) );
            }
            continue;
         }
         if( char* const next = detail::put_boolean( w, cell, kind ) ) {
            w = next;
            continue;
         }
         out.advance( w );
         if( write_cell( out, cell.text(), kind ) ) {
            m->run_text.emplace_back( m->runs, k, std::string( cell.text() ) );
         }
         out.reserve( room );
         w = out.cursor();
      }
      *w++ = '}';
      out.advance( w );
   };
   benchlog::detail::with_moves( row.line, readable, loop );
   if( !trailing ) {
      m->rows_without_separator.push_back( m->runs );
   }
   ++m->runs;
}

void document_writer::on_progress_begin( const progress_header& header )
{
   auto& out = m->out;
   m->close_runs();
   m->in_progress = true;
   m->progress_copy = header;
   m->progress_kinds.clear();
   for( const auto& p : header.properties ) {
      m->progress_kinds.push_back( kind_of_type( p.type ) );
   }
   out.put( ",\"progress\":{\"properties\":" );
   write_properties( out, header.properties );
   out.put( ",\"runs\":[" );
}

void document_writer::on_progress_run( const progress_run_view& row )
{
   auto& out = m->out;
   if( m->progress_runs > 0 ) {
      out.put( ',' );
   }
   auto& samples = m->samples;
   const char* readable = nullptr;
   std::size_t text_size = 0;
   if( row.samples == nullptr ) {
      // Cells the writer scanned lie in the input, which may be read past them.
      readable = benchlog::detail::readable_end( row.line, m->input );
      benchlog::detail::scan_progress_cells( row.line, samples, m->masks, readable );
      text_size = row.line.size();
   }
   else {
      samples.values.clear();
      samples.ends.clear();
      for( const auto& sample : *row.samples ) {
         for( const std::string_view v : sample ) {
            samples.values.push_back( benchlog::detail::classify( v ) );
            text_size += v.size();
         }
         samples.ends.push_back( samples.values.size() );
      }
   }
   // Room for what the loop copies without checks: the values with their
   // commas, the brackets, and the 16 bytes a move may write past a value.
   const std::size_t room = text_size + samples.values.size() + 3 * samples.ends.size() + 2 + 16;
   out.reserve( room );
   // Plain pointers: the stores through w could alias a vector's own.
   const value_kind* const kinds = m->progress_kinds.data();
   const std::size_t kind_count = m->progress_kinds.size();
   const auto* const values = samples.values.data();
   const std::size_t* const ends = samples.ends.data();
   const std::size_t sample_count = samples.ends.size();
   const auto loop = [ & ]( auto whole_moves ) {
      char* w = out.cursor();
      *w++ = '[';
      for( std::size_t s = 0; s < sample_count; ++s ) {
         if( s > 0 ) {
            *w++ = ',';
         }
         *w++ = '[';
         const auto* const cell_at = values + ( s == 0 ? 0 : ends[ s - 1 ] );
         const std::size_t cell_count = ends[ s ] - ( s == 0 ? 0 : ends[ s - 1 ] );
         for( std::size_t v = 0; v < cell_count; ++v ) {
            if( v > 0 ) {
               *w++ = ',';
            }
            const value_kind kind = v < kind_count ? kinds[ v ] : value_kind::unknown;
            // A number write_cell would copy as it is, without its second scan.
            const auto& cell = cell_at[ v ];
            if( benchlog::detail::copied( benchlog::detail::copied_classes( kind ), cell.kind ) ) {
               w = benchlog::detail::put_cell( w, cell, whole_moves );
               if( kind == value_kind::real && cell.long_digits ) {
                  m->progress_text.emplace_back( m->progress_runs, s, v, std::string( cell.text() ) );
               }
               continue;
            }
            out.advance( w );
            if( write_cell( out, cell.text(), kind ) ) {
               m->progress_text.emplace_back( m->progress_runs, s, v, std::string( cell.text() ) );
            }
            out.reserve( room );
            w = out.cursor();
         }
         *w++ = ']';
      }
      *w++ = ']';
      out.advance( w );
   };
   benchlog::detail::with_moves( row.line, readable, loop );
   ++m->progress_runs;
}

void document_writer::on_planner_end( const position& /*dot*/ )
{
   auto& out = m->out;
   if( m->in_progress ) {
      m->close_progress();
   }
   else {
      m->close_runs();
   }
   const auto& h = m->header_copy;
   std::vector< std::pair< std::string_view, std::string > > layout;
   if( !canonical( h.common_count, h.common.size(), common_words ) ) {
      layout.emplace_back( "common_count", line_of( h.common_count ) );
   }
   if( !canonical( h.property_count, h.properties.size(), run_property_words ) ) {
      layout.emplace_back( "property_count", line_of( h.property_count ) );
   }
   if( !canonical( h.run_count, m->runs, run_words ) ) {
      layout.emplace_back( "run_count", line_of( h.run_count ) );
   }
   if( !layout.empty() || !m->rows_without_separator.empty() ) {
      out.put( ",\"layout\":" );
      object_writer o( out );
      for( const auto& [ k, v ] : layout ) {
         o.string( k, v );
      }
      if( !m->rows_without_separator.empty() ) {
         o.key( "rows_without_separator" );
         out.put( '[' );
         for( std::size_t k = 0; k < m->rows_without_separator.size(); ++k ) {
            if( k > 0 ) {
               out.put( ',' );
            }
            out.put( std::to_string( m->rows_without_separator[ k ] ) );
         }
         out.put( ']' );
      }
      o.close();
   }
   out.put( '}' );
}

void document_writer::on_end( const layout& lines )
{
   auto& out = m->out;
   out.put( ']' );
   if( m->planner_count && !canonical( *m->planner_count, m->planners, planner_words ) ) {
      m->top_layout.emplace_back( "planner_count", line_of( *m->planner_count ) );
   }
   if( lines.crlf ) {
      m->top_layout.emplace_back( "crlf", "" );
   }
   if( lines.cr ) {
      m->top_layout.emplace_back( "cr", "" );
   }
   if( !lines.final_newline ) {
      m->top_layout.emplace_back( "final_newline", "" );
   }
   if( !m->top_layout.empty() ) {
      out.put( ",\"layout\":" );
      object_writer o( out );
      for( const auto& [ k, v ] : m->top_layout ) {
         o.key( k );
         if( k == "crlf" || k == "cr" ) {
            out.put( "true" );
         }
         else if( k == "final_newline" ) {
            out.put( "false" );
         }
         else {
            write_string( out, v );
         }
      }
      o.close();
   }
   out.put( "}\n" );
   out.drain();
}

void write_document( const document& doc, std::ostream& out )
{
   document_writer writer( out );
   replay( doc, writer );
}

std::string to_json_string( const document& doc )
{
   std::ostringstream out;
   write_document( doc, out );
   return out.str();
}

}  // namespace benchlog::json
