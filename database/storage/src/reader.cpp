// The parser side of a merge: one log, parsed and validated in one pass on a
// worker thread, turned into rows with the reference's conventions
// (spec/database.md, "Values" and "Conventions").
// The value conventions are in value_rules, the reference's text reading in
// reference_text, the input files (hashing, standard input) in input_files.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <utility>

#include "benchlog/parser.hpp"
#include "benchlog/reference_schema.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "input_files.hpp"
#include "messages.hpp"
#include "reference_text.hpp"
#include "sha256.hpp"
#include "value_rules.hpp"

namespace benchlog::storage::detail {

namespace {

// Rows go to the writer in messages of about this size.
constexpr std::size_t arena_limit = 256u << 10;
constexpr std::size_t cell_limit = 32768;

class log_reader : public handler {
public:
   // With `hash`, the log's bytes are hashed as the parser goes past them and the
   // hash is sent at the end (the log was not hashed before parsing).
   log_reader( channel& out, sha256* hash ) : m_out( out ), m_hash( hash ) { m_rows = fresh_rows(); }
   ~log_reader() { m_out.recycle( std::move( m_rows ) ); }
   log_reader( const log_reader& ) = delete;
   log_reader& operator=( const log_reader& ) = delete;

   void on_begin( std::string_view /*name*/, std::string_view input ) override
   {
      m_input = input;
      m_release = in_file_mapping( input );
      m_page = std::size_t( ::sysconf( _SC_PAGESIZE ) );
   }

   void on_preamble( const preamble& pre, dialect d ) override
   {
      experiment_message m = experiment( pre, d );
      std::size_t bytes = 1024;
      for( const auto& f : m.fields ) {
         bytes += f.v.s.size() + f.column.size() + 64;
      }
      m_out.push( std::move( m ), bytes );
   }

   void on_planner_begin( const planner_header& h ) override
   {
      flush();
      planner_message m;
      m.name = h.name.value;
      for( const auto& c : h.common ) {
         // Each raw line, its newline and ';', as the reference concatenates them.
         m.settings += c.name;
         m.settings += " = ";
         m.settings += c.value;
         m.settings += "\n;";
      }
      columns_of( h.properties, m.columns, m.keep, m_rules );
      const std::size_t bytes = 1024 + m.settings.size() + m.columns.size() * 64;
      m_out.push( std::move( m ), bytes );
      m_rows.progress = false;
   }

   void on_run( const run_view& row ) override
   {
      const auto& cells = *row.cells;
      for( std::size_t j = 0; j < cells.size(); ++j ) {
         add_cell( cells[ j ], j < m_rules.size() ? m_rules[ j ] : rule::text );
      }
      m_rows.widths.push_back( std::uint32_t( cells.size() ) );
      ++m_rows.rows;
      row_done( row.pos.byte );
   }

   void on_progress_begin( const progress_header& h ) override
   {
      flush();
      progress_message m;
      columns_of( h.properties, m.columns, m.keep, m_rules );
      const std::size_t bytes = 1024 + m.columns.size() * 64;
      m_out.push( std::move( m ), bytes );
      m_rows.progress = true;
   }

   void on_progress_run( const progress_run_view& row ) override
   {
      for( const auto& sample : *row.samples ) {
         for( std::size_t j = 0; j < sample.size(); ++j ) {
            add_cell( sample[ j ], j < m_rules.size() ? m_rules[ j ] : rule::text );
         }
         m_rows.widths.push_back( std::uint32_t( sample.size() ) );
         m_rows.run_index.push_back( std::uint32_t( row.index ) );
         ++m_rows.rows;
      }
      row_done( row.pos.byte );
   }

   void on_planner_end( const position& /*dot*/ ) override
   {
      flush();
      m_out.push( planner_end_message{}, 64 );
   }

   void on_end( const layout& /*lines*/ ) override
   {
      flush();
      if( m_hash != nullptr ) {
         hash_upto( m_input.size() );
         hash_message h;
         h.sha256 = m_hash->finish_hex();
         h.size = m_input.size();
         m_out.push( std::move( h ), 128 );
      }
   }

   void finish()
   {
      flush();
   }

private:
   experiment_message experiment( const preamble& pre, dialect d )
   {
      const bool moveit = d == dialect::moveit_legacy || d == dialect::moveit_legacy_start || d == dialect::moveit_legacy_setup;
      const auto raw = [ & ]( const position& p ) { return line_at( m_input, p.byte ); };
      experiment_message m;

      std::string version = reference_schema::no_version;
      if( pre.library ) {
         const auto tokens = py_split( raw( pre.library->pos ) );
         if( tokens.size() >= 2 && tokens[ 1 ] == "version" ) {
            version = reference_schema::version_text( tokens.front(), tokens.back() );
         }
      }

      value setup = value::null();
      value cpuinfo = value::null();
      value seed = value::null();
      value memory = value::null();
      if( moveit ) {
         // The reference's --moveit: the goal name is the setup, no cpuinfo, seed '0', memory 0.
         if( pre.goal_name ) {
            setup = value::text( whole_name( *pre.goal_name, raw( pre.goal_name->pos ) ) );
         }
         else if( pre.setup ) {
            setup = value::text( universal_newlines( pre.setup->text ) );
         }
         seed = value::text( "0" );
         memory = value::real( 0.0 );
      }
      else {
         blocks( pre, setup, cpuinfo );
         if( pre.seed ) {
            const auto tokens = py_split( raw( pre.seed->pos ) );
            seed = value::text( tokens.empty() ? pre.seed->value : std::string( tokens.front() ) );
         }
         if( pre.memory_limit ) {
            memory = header_number( pre.memory_limit->value );
         }
      }
      std::int64_t runcount = -1;
      if( pre.run_count ) {
         runcount = parse_int64( pre.run_count->value ).value_or( -1 );
      }
      const auto date_tokens = py_split( raw( pre.date.pos ) );
      std::string date;
      for( std::size_t i = 2; i < date_tokens.size(); ++i ) {
         date += i > 2 ? " " : "";
         date += date_tokens[ i ];
      }

      // The fixed columns after id, in the order of reference_schema::experiments
      // (name, totaltime, timelimit, memorylimit, runcount, version, hostname,
      // cpuinfo, date, seed, setup): the names come from there.
      value fixed[] = { value::text( whole_name( pre.experiment, raw( pre.experiment.pos ) ) ),
                        header_number( pre.total_time.value ),
                        header_number( pre.time_limit.value ),
                        std::move( memory ),
                        value::integer( runcount ),
                        value::text( version ),
                        value::text( whole_name( pre.hostname, raw( pre.hostname.pos ) ) ),
                        std::move( cpuinfo ),
                        value::text( date ),
                        std::move( seed ),
                        std::move( setup ) };
      static_assert( std::size( fixed ) + 1 == reference_schema::experiments.size() );
      for( std::size_t k = 0; k < std::size( fixed ); ++k ) {
         m.fields.push_back( { reference_schema::experiments[ k + 1 ].name, std::move( fixed[ k ] ) } );
      }

      // Experiment properties: the reference splits the stripped line on ' = ' and
      // its left part on ' '; the last word is the type, the others run together.
      for( const auto& p : pre.experiment_properties ) {
         const std::string_view line = py_strip( raw( p.pos ) );
         std::string_view left = line;
         std::string_view right;
         if( const std::size_t eq = line.find( " = " ); eq != std::string_view::npos ) {
            left = line.substr( 0, eq );
            right = line.substr( eq + 3 );
            right = right.substr( 0, right.find( " = " ) );
         }
         std::vector< std::string_view > words;
         for( std::size_t start = 0;; ) {
            const std::size_t space = left.find( ' ', start );
            words.push_back( left.substr( start, space == std::string_view::npos ? std::string_view::npos : space - start ) );
            if( space == std::string_view::npos ) {
               break;
            }
            start = space + 1;
         }
         std::string column = join( words, words.size() - 1, "" );
         std::replace( column.begin(), column.end(), '-', '_' );
         std::string type_word( words.back() );
         if( column.empty() ) {
            // Untyped (October 2015): the reference fails; keep the name, untyped.
            column.clear();
            for( char c : p.name ) {
               if( c != ' ' ) {
                  column += c == '-' ? '_' : c;
               }
            }
            type_word.clear();
         }
         const rule r = rule_of( type_word );
         value v = map_value( right, r, true );
         // A dict in the reference: a repeated name keeps its place, the last value wins.
         const auto same = std::find_if( m.properties.begin(), m.properties.end(), [ & ]( const column_spec& c ) { return c.name == column; } );
         if( same != m.properties.end() ) {
            m.fields[ 11 + std::size_t( same - m.properties.begin() ) ].v = std::move( v );
         }
         else {
            m.properties.push_back( column_spec{ column, safe_type( type_word ) } );
            m.fields.push_back( { column, std::move( v ) } );
         }
      }
      if( pre.start_name ) {
         // The benninge fork's start state: its own column, as that fork's reader did.
         m.properties.push_back( column_spec{ "start_name", "TEXT" } );
         m.fields.push_back( { "start_name", value::text( whole_name( *pre.start_name, raw( pre.start_name->pos ) ) ) } );
      }
      m.enums = pre.enums;
      return m;
   }

   // setup and cpuinfo as the reference reads them: a block whose text lacks its
   // final newline runs on to the next line that starts with "|>>>".
   void blocks( const preamble& pre, value& setup, value& cpuinfo )
   {
      if( !pre.setup ) {
         return;
      }
      const auto unterminated = []( const std::optional< multi_line_block >& b ) { return b && !b->text.empty() && b->text.back() != '\n'; };
      if( unterminated( pre.setup ) || unterminated( pre.cpuinfo ) ) {
         std::size_t at = next_line( m_input, pre.setup->pos.byte );
         std::string text;
         if( reference_block( m_input, at, text ) ) {
            setup = value::text( universal_newlines( text ) );
            if( m_input.substr( at, 4 ) == "<<<|" ) {
               at = next_line( m_input, at );
               if( reference_block( m_input, at, text ) ) {
                  cpuinfo = value::text( universal_newlines( text ) );
               }
            }
            return;
         }
      }
      setup = value::text( universal_newlines( pre.setup->text ) );
      if( pre.cpuinfo ) {
         cpuinfo = value::text( universal_newlines( pre.cpuinfo->text ) );
      }
   }

   void add_cell( std::string_view t, rule r )
   {
      const mapped m = map_cell( t, r );
      cell c;
      c.k = m.k;
      c.i = m.i;
      if( m.k == cell::kind::text || m.k == cell::kind::integer ) {
         c.offset = m_rows.arena.size();
         c.size = std::uint32_t( m.text.size() );
         m_rows.arena.append( m.text.data(), m.text.size() );
         if( m.rewritten ) {
            std::replace( m_rows.arena.begin() + std::ptrdiff_t( c.offset ), m_rows.arena.end(), ',', '.' );
         }
      }
      m_rows.cells.push_back( c );
   }

   void row_done( std::size_t byte )
   {
      m_rows.end_byte = byte;
      if( m_rows.arena.size() >= arena_limit || m_rows.cells.size() >= cell_limit ) {
         flush();
      }
      if( m_hash != nullptr && byte > m_hashed + ( 4u << 20 ) ) {
         hash_upto( byte );
      }
      if( m_release && byte > m_released + ( 8u << 20 ) ) {
         // Keep the resident set flat: the rows behind are copied (and hashed) already.
         const std::size_t upto = std::min( m_hash != nullptr ? m_hashed : byte, byte - ( 1u << 20 ) ) / m_page * m_page;
         if( upto > m_released ) {
            ::madvise( const_cast< char* >( m_input.data() ) + m_released, upto - m_released, MADV_DONTNEED );
            m_released = upto;
         }
      }
   }

   void hash_upto( std::size_t byte )
   {
      m_hash->update( m_input.data() + m_hashed, byte - m_hashed );
      m_hashed = byte;
   }

   void flush()
   {
      if( m_rows.rows == 0 ) {
         return;
      }
      const bool progress = m_rows.progress;
      const std::size_t bytes = m_rows.arena.size() + m_rows.cells.size() * sizeof( cell ) + m_rows.widths.size() * 8 + 256;
      rows_message next = fresh_rows();
      next.progress = progress;
      m_out.push( std::exchange( m_rows, std::move( next ) ), bytes );
   }

   // An empty row buffer: one the writer is done with (of this log or another), or new.
   rows_message fresh_rows()
   {
      rows_message next;
      if( m_out.take_spare( next ) ) {
         next.rows = 0;
         next.progress = false;
         next.end_byte = 0;
         next.widths.clear();
         next.run_index.clear();
         next.cells.clear();
         next.arena.clear();
      }
      else {
         next.arena.reserve( arena_limit + ( 64u << 10 ) );
         next.cells.reserve( cell_limit + 4096 );
         next.widths.reserve( cell_limit );
      }
      return next;
   }

   channel& m_out;
   sha256* m_hash;
   std::size_t m_hashed = 0;
   std::string_view m_input;
   bool m_release = false;
   std::size_t m_released = 0;
   std::size_t m_page = 4096;
   std::vector< rule > m_rules;
   rows_message m_rows;
};

}  // namespace

void read_log( const std::string& path, const std::string& display_name, bool hash_first, channel& out )
{
   try {
      spooled_stdin spool;
      std::string source = path;
      sha256 incremental;
      bool hashed = false;
      if( path == "-" ) {
         hash_message hash;
         if( spool_stdin( spool, hash ) ) {
            source = spool.path;
         }
         out.push( std::move( hash ), 128 );
         hashed = true;
      }
      else if( hash_first || cr_line_ends( path ) ) {
         hash_message hash;
         hash_file( path, hash );
         out.push( std::move( hash ), 128 );
         hashed = true;
      }

      validator check( display_name );
      log_reader reader( out, hashed ? nullptr : &incremental );
      tee_handler both( { &check, &reader } );
      const parse_result parsed = parse_file( source, both );
      reader.finish();
      end_message end;
      end.report = check.finish( parsed );
      end.parsed = parsed.ok;
      out.close( std::move( end ) );
   }
   catch( const cancelled& ) {
      out.close( end_message{} );
   }
   catch( const std::exception& e ) {
      end_message end;
      end.report.file = display_name;
      diagnostic d;
      d.id = code::io_error;
      d.file = display_name;
      d.message = std::string( "cannot read: " ) + e.what();
      end.report.diagnostics.push_back( std::move( d ) );
      end.report.errors = 1;
      out.close( std::move( end ) );
   }
}

}  // namespace benchlog::storage::detail
