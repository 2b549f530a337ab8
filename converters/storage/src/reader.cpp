// The parser side of a merge: one log, parsed and validated in one pass on a
// worker thread, turned into rows with the reference's conventions
// (spec/database.md, "Values" and "Conventions").
// Long because it holds the reference's value conventions and the one handler that applies them
// to the parser's events, with the input's hashing and mapping, kept with the reader they serve.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <utility>

#include "benchlog/parser.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "messages.hpp"
#include "sha256.hpp"

namespace benchlog::storage::detail {

namespace {

// What Python's str.split() and str.strip() take for whitespace (ASCII part).
bool py_space( char c ) noexcept
{
   return c == ' ' || ( c >= '\t' && c <= '\r' ) || ( c >= '\x1c' && c <= '\x1f' );
}

std::vector< std::string_view > py_split( std::string_view s )
{
   std::vector< std::string_view > out;
   std::size_t i = 0;
   while( i < s.size() ) {
      while( i < s.size() && py_space( s[ i ] ) ) {
         ++i;
      }
      const std::size_t start = i;
      while( i < s.size() && !py_space( s[ i ] ) ) {
         ++i;
      }
      if( i > start ) {
         out.push_back( s.substr( start, i - start ) );
      }
   }
   return out;
}

std::string_view py_strip( std::string_view s ) noexcept
{
   while( !s.empty() && py_space( s.front() ) ) {
      s.remove_prefix( 1 );
   }
   while( !s.empty() && py_space( s.back() ) ) {
      s.remove_suffix( 1 );
   }
   return s;
}

// Python reads logs with universal newlines: "\r\n" and a lone "\r" become "\n".
std::string universal_newlines( std::string_view s )
{
   std::string out;
   out.reserve( s.size() );
   for( std::size_t i = 0; i < s.size(); ++i ) {
      if( s[ i ] == '\r' ) {
         out += '\n';
         if( i + 1 < s.size() && s[ i + 1 ] == '\n' ) {
            ++i;
         }
      }
      else {
         out += s[ i ];
      }
   }
   return out;
}

std::string join( const std::vector< std::string_view >& parts, std::size_t count, std::string_view separator )
{
   std::string out;
   for( std::size_t i = 0; i < count; ++i ) {
      if( i > 0 ) {
         out += separator;
      }
      out += parts[ i ];
   }
   return out;
}

// How the cells of a column are stored (spec/database.md, "Values").
enum class rule : std::uint8_t {
   text,      // '', nan, inf -> NULL (the reference), anything else as text
   numeric,   // also every other non-finite spelling -> NULL (fix)
   integer,   // numeric; canonical integers are handed over as integers too
   boolean,   // integer; also true/false -> 1/0 (fix)
   real,      // numeric; also comma decimals -> '.' decimals (fix)
};

rule rule_of( std::string_view type_word )
{
   switch( kind_of_type( type_word ) ) {
      case value_kind::boolean:
         return rule::boolean;
      case value_kind::real:
         return rule::real;
      case value_kind::integer:
      case value_kind::enum_index:
         return rule::integer;
      case value_kind::text:
         return rule::text;
      case value_kind::unknown:
         break;
   }
   const std::string affinity = safe_type( type_word );
   return ( affinity == "INTEGER" || affinity == "REAL" || affinity == "NUMERIC" ) ? rule::numeric : rule::text;
}

bool lower_equals( std::string_view t, std::string_view lower ) noexcept
{
   if( t.size() != lower.size() ) {
      return false;
   }
   for( std::size_t i = 0; i < t.size(); ++i ) {
      const char c = ( t[ i ] >= 'A' && t[ i ] <= 'Z' ) ? char( t[ i ] + 32 ) : t[ i ];
      if( c != lower[ i ] ) {
         return false;
      }
   }
   return true;
}

// nan, inf, infinity in any case, with an optional sign.
bool nonfinite_word( std::string_view t ) noexcept
{
   if( !t.empty() && ( t.front() == '+' || t.front() == '-' ) ) {
      t.remove_prefix( 1 );
   }
   return lower_equals( t, "nan" ) || lower_equals( t, "inf" ) || lower_equals( t, "infinity" );
}

bool is_digit( char c ) noexcept
{
   return c >= '0' && c <= '9';
}

// The reference stores NULL for exactly these; everything else is bound as text.
bool reference_null( std::string_view t ) noexcept
{
   return t.empty() || t == "nan" || t == "inf";
}

struct mapped {
   cell::kind k;
   std::string_view text;
   bool rewritten = false;   // text is a comma decimal with the comma to be replaced
   std::int64_t i = 0;
};

// "0" or [-][1-9][0-9]* with at most 18 digits: the text SQLite would turn into
// exactly this integer, and that it writes back for it.
bool canonical_integer( std::string_view t, std::int64_t& out ) noexcept
{
   const bool negative = !t.empty() && t.front() == '-';
   const std::string_view digits = negative ? t.substr( 1 ) : t;
   if( digits.empty() || digits.size() > 18 || ( digits.front() == '0' && ( digits.size() > 1 || negative ) ) ) {
      return false;
   }
   std::int64_t v = 0;
   for( const char c : digits ) {
      if( !is_digit( c ) ) {
         return false;
      }
      v = v * 10 + ( c - '0' );
   }
   out = negative ? -v : v;
   return true;
}

mapped map_cell( std::string_view t, rule r ) noexcept
{
   if( reference_null( t ) ) {
      return { cell::kind::null, {} };
   }
   const char c = t.front();
   const bool starts_like_number = is_digit( c ) || ( ( c == '-' || c == '+' || c == '.' ) && t.size() > 1 && ( is_digit( t[ 1 ] ) || t[ 1 ] == '.' ) );
   if( r == rule::text ) {
      return { cell::kind::text, t };
   }
   if( starts_like_number ) {
      std::int64_t i = 0;
      if( ( r == rule::integer || r == rule::boolean ) && canonical_integer( t, i ) ) {
         return { cell::kind::integer, t, false, i };
      }
      if( r == rule::real && std::memchr( t.data(), ',', t.size() ) != nullptr && interpret( t, value_kind::real ).comma_decimal ) {
         return { cell::kind::text, t, true };
      }
      return { cell::kind::text, t };
   }
   if( nonfinite_word( t ) ) {
      return { cell::kind::null, {} };
   }
   if( r == rule::boolean ) {
      if( t == "true" ) {
         return { cell::kind::one, {} };
      }
      if( t == "false" ) {
         return { cell::kind::zero, {} };
      }
   }
   return { cell::kind::text, t };
}

// The same for a single value (experiment properties).
value map_value( std::string_view t, rule r, bool empty_is_text )
{
   if( t.empty() && empty_is_text ) {
      return value::text( std::string() );
   }
   const mapped m = map_cell( t, r );
   switch( m.k ) {
      case cell::kind::null:
         return value::null();
      case cell::kind::zero:
         return value::integer( 0 );
      case cell::kind::one:
         return value::integer( 1 );
      case cell::kind::integer:   // bound as text, like the reference (experiment columns are few)
      case cell::kind::text:
         break;
   }
   std::string s( m.text );
   if( m.rewritten ) {
      std::replace( s.begin(), s.end(), ',', '.' );
   }
   return value::text( std::move( s ) );
}

// A number of the header (float() in the reference); comma decimals are read too.
value header_number( const std::string& token )
{
   if( const auto d = parse_double( token ) ) {
      return value::real( *d );
   }
   const typed_value v = interpret( token, value_kind::real );
   if( v.t == typed_value::tag::real ) {
      return value::real( v.r );
   }
   return value::null();
}

// The text after a keyword: whole (fix: the reference keeps the last word) but
// without surrounding blanks; the reference's last token when there is no text.
std::string whole_name( const text_line& t, std::string_view raw_line )
{
   const std::string_view s = py_strip( t.value );
   if( !s.empty() ) {
      return std::string( s );
   }
   const auto tokens = py_split( raw_line );
   return tokens.empty() ? std::string() : std::string( tokens.back() );
}

// The reference's multi-line read: lines after the opening line up to a line that
// starts with "|>>>". Returns false when there is none (the reference loops forever).
bool reference_block( std::string_view input, std::size_t& at, std::string& text )
{
   text.clear();
   while( at < input.size() ) {
      std::size_t end = input.find( '\n', at );
      end = end == std::string_view::npos ? input.size() : end + 1;
      const std::string_view line = input.substr( at, end - at );
      at = end;
      if( line.substr( 0, 4 ) == "|>>>" ) {
         return true;
      }
      text += line;
   }
   return false;
}

std::size_t next_line( std::string_view input, std::size_t at ) noexcept
{
   const std::size_t end = input.find( '\n', at );
   return end == std::string_view::npos ? input.size() : end + 1;
}

column_spec run_column( const property_decl& p )
{
   // The reference: type = last word, column = the other words joined by '_'.
   const std::string line = p.type.empty() ? p.name : p.name + " " + p.type;
   const auto tokens = py_split( line );
   if( tokens.size() >= 2 ) {
      return column_spec{ join( tokens, tokens.size() - 1, "_" ), safe_type( tokens.back() ) };
   }
   // One word: the reference cannot read it; keep the word as the column, untyped.
   return column_spec{ tokens.empty() ? p.name : std::string( tokens.front() ), safe_type( "" ) };
}

std::string type_word_of( const property_decl& p )
{
   const std::string line = p.type.empty() ? p.name : p.name + " " + p.type;
   const auto tokens = py_split( line );
   return tokens.size() >= 2 ? std::string( tokens.back() ) : std::string();
}

bool ascii_iequals( std::string_view a, std::string_view b ) noexcept
{
   if( a.size() != b.size() ) {
      return false;
   }
   for( std::size_t i = 0; i < a.size(); ++i ) {
      char x = a[ i ];
      char y = b[ i ];
      x = ( x >= 'A' && x <= 'Z' ) ? char( x + 32 ) : x;
      y = ( y >= 'A' && y <= 'Z' ) ? char( y + 32 ) : y;
      if( x != y ) {
         return false;
      }
   }
   return true;
}

// Columns of a planner's properties; a property listed twice (moveit_benchmark_suite
// repeats 'time' and 'success') keeps its first cell.
void columns_of( const std::vector< property_decl >& properties, std::vector< column_spec >& columns, std::vector< int >& keep, std::vector< rule >& rules )
{
   columns.clear();
   keep.clear();
   rules.clear();
   for( const auto& p : properties ) {
      column_spec c = run_column( p );
      rules.push_back( rule_of( type_word_of( p ) ) );
      int place = -1;
      for( std::size_t i = 0; i < columns.size(); ++i ) {
         if( ascii_iequals( columns[ i ].name, c.name ) ) {
            place = int( i );
            break;
         }
      }
      if( place >= 0 ) {
         keep.push_back( -1 );
         continue;
      }
      keep.push_back( int( columns.size() ) );
      columns.push_back( std::move( c ) );
   }
}

// True when `input` lies in a file mapping: then its pages may be dropped from
// this process (MADV_DONTNEED) behind the parser and read again on demand.
bool in_file_mapping( std::string_view input )
{
   if( input.empty() ) {
      return false;
   }
   const auto address = reinterpret_cast< std::uintptr_t >( input.data() );
   if( address % std::uintptr_t( ::sysconf( _SC_PAGESIZE ) ) != 0 ) {
      return false;
   }
   std::ifstream maps( "/proc/self/maps" );
   std::string line;
   while( std::getline( maps, line ) ) {
      unsigned long long start = 0;
      unsigned long long end = 0;
      unsigned long long offset = 0;
      unsigned long long inode = 0;
      char perms[ 8 ] = {};
      char device[ 16 ] = {};
      if( std::sscanf( line.c_str(), "%llx-%llx %7s %llx %15s %llu", &start, &end, perms, &offset, device, &inode ) != 6 ) {
         continue;
      }
      if( address >= start && address < end ) {
         return inode != 0 && perms[ 1 ] != 'w' && address + input.size() <= end + std::uintptr_t( ::sysconf( _SC_PAGESIZE ) );
      }
   }
   return false;
}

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

      std::string version = "OMPL 0.0.0";
      if( pre.library ) {
         const auto tokens = py_split( raw( pre.library->pos ) );
         if( tokens.size() >= 2 && tokens[ 1 ] == "version" ) {
            version = std::string( tokens.front() ) + " " + std::string( tokens.back() );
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

      m.fields.push_back( { "name", value::text( whole_name( pre.experiment, raw( pre.experiment.pos ) ) ) } );
      m.fields.push_back( { "totaltime", header_number( pre.total_time.value ) } );
      m.fields.push_back( { "timelimit", header_number( pre.time_limit.value ) } );
      m.fields.push_back( { "memorylimit", std::move( memory ) } );
      m.fields.push_back( { "runcount", value::integer( runcount ) } );
      m.fields.push_back( { "version", value::text( version ) } );
      m.fields.push_back( { "hostname", value::text( whole_name( pre.hostname, raw( pre.hostname.pos ) ) ) } );
      m.fields.push_back( { "cpuinfo", std::move( cpuinfo ) } );
      m.fields.push_back( { "date", value::text( date ) } );
      m.fields.push_back( { "seed", std::move( seed ) } );
      m.fields.push_back( { "setup", std::move( setup ) } );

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

// SHA-256 of a file, read (not mapped) so that it leaves the resident set alone.
bool hash_file( const std::string& path, hash_message& out )
{
   const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC );
   if( fd < 0 ) {
      return false;
   }
   ::posix_fadvise( fd, 0, 0, POSIX_FADV_SEQUENTIAL );
   sha256 h;
   std::vector< char > buffer( 1u << 20 );
   bool ok = true;
   for( ;; ) {
      const ssize_t n = ::read( fd, buffer.data(), buffer.size() );
      if( n < 0 ) {
         if( errno == EINTR ) {
            continue;
         }
         ok = false;
         break;
      }
      if( n == 0 ) {
         break;
      }
      h.update( buffer.data(), std::size_t( n ) );
      out.size += std::uint64_t( n );
   }
   ::close( fd );
   if( ok ) {
      out.sha256 = h.finish_hex();
   }
   return ok;
}

// True when the file's first line ends with a lone CR: the parser then reads a copy
// with LF line ends (spec/format.md), so the log's hash must come from the file.
bool cr_line_ends( const std::string& path )
{
   const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC );
   if( fd < 0 ) {
      return false;
   }
   std::vector< char > buffer( 1u << 16 );
   bool cr = false;
   for( std::size_t read_so_far = 0; read_so_far < ( std::size_t( 16 ) << 20 ); ) {
      const ssize_t n = ::read( fd, buffer.data(), buffer.size() );
      if( n < 0 && errno == EINTR ) {
         continue;
      }
      if( n <= 0 ) {
         break;
      }
      const std::string_view chunk( buffer.data(), std::size_t( n ) );
      const std::size_t end = chunk.find_first_of( "\r\n" );
      if( end != std::string_view::npos ) {
         char next = '\0';
         if( chunk[ end ] == '\r' && end + 1 == chunk.size() && ::read( fd, &next, 1 ) != 1 ) {
            next = '\0';
         }
         cr = chunk[ end ] == '\r' && ( end + 1 < chunk.size() ? chunk[ end + 1 ] != '\n' : next != '\n' );
         break;
      }
      read_so_far += std::size_t( n );
   }
   ::close( fd );
   return cr;
}

// Standard input, copied to an unlinked-on-exit temporary file while hashing it.
struct spooled_stdin {
   std::string path;
   ~spooled_stdin()
   {
      if( !path.empty() ) {
         ::unlink( path.c_str() );
      }
   }
};

bool spool_stdin( spooled_stdin& spool, hash_message& out )
{
   const char* tmpdir = std::getenv( "TMPDIR" );
   std::string pattern = std::string( tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp" ) + "/benchlog-merge-XXXXXX";
   const int fd = ::mkstemp( pattern.data() );
   if( fd < 0 ) {
      return false;
   }
   spool.path = pattern;
   sha256 h;
   std::vector< char > buffer( 1u << 16 );
   bool ok = true;
   while( std::cin ) {
      std::cin.read( buffer.data(), std::streamsize( buffer.size() ) );
      const auto n = std::size_t( std::cin.gcount() );
      h.update( buffer.data(), n );
      out.size += n;
      for( std::size_t done = 0; done < n; ) {
         const ssize_t w = ::write( fd, buffer.data() + done, n - done );
         if( w < 0 ) {
            ok = false;
            break;
         }
         done += std::size_t( w );
      }
   }
   ::close( fd );
   out.sha256 = h.finish_hex();
   return ok;
}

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
