// The rules of the writer API: which names, types and values it accepts (each
// refusal an std::invalid_argument that says why), and how values become text.
#include "log_writer_data.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <tuple>
#include <unistd.h>
#include "benchlog/reference_schema.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "sql_words.hpp"

namespace benchlog::detail::writing {



[[noreturn]] void reject( const std::string& message )
{
   throw std::invalid_argument( "benchlog::log_writer: " + message );
}

bool is_control( char c ) noexcept
{
   const auto u = static_cast< unsigned char >( c );
   return u < 0x20 || u == 0x7f;
}

bool has_control( const std::string& s ) noexcept
{
   return std::any_of( s.begin(), s.end(), is_control );
}

bool has_space( const std::string& s ) noexcept
{
   return std::any_of( s.begin(), s.end(), []( char c ) { return c == ' ' || is_control( c ); } );
}

// A one-line text (experiment name, date, planner name, parameter name).
void check_line( const std::string& s, const char* what )
{
   if( s.empty() ) {
      reject( std::string( what ) + " is empty" );
   }
   if( has_control( s ) ) {
      reject( std::string( what ) + " '" + s + "' contains a newline or another control character" );
   }
   if( s.front() == ' ' || s.back() == ' ' ) {
      reject( std::string( what ) + " '" + s + "' starts or ends with a space" );
   }
}

void check_new_planner_name( const std::string& name, const std::vector< std::unique_ptr< planner_data > >& planners )
{
   for( const auto& p : planners ) {
      if( p->name == name ) {
         reject( "planner '" + name + "' is already in the experiment (E218): give each planner its own name" );
      }
   }
}

std::string to_lower( std::string s )
{
   for( char& c : s ) {
      c = char( std::tolower( static_cast< unsigned char >( c ) ) );
   }
   return s;
}

// The column the reference reader makes of a name: words joined by '_' in runs
// and progress, run together with '-' -> '_' in experiments.
// The column of a property name (benchlog/reference_schema.hpp's naming rules).
std::string column_of( const std::string& name, property_set::table of )
{
   return of == property_set::table::experiments ? experiment_column_name( name ) : run_column_name( name );
}

const char* table_name( property_set::table of ) noexcept
{
   switch( of ) {
      case property_set::table::runs:
         return "runs";
      case property_set::table::progress:
         return "progress";
      case property_set::table::experiments:
         break;
   }
   return "experiments";
}

// Property names become database columns, unquoted in the reference reader's
// SQL: words of letters, digits and '_' separated by single spaces, starting
// with a letter, no SQL keyword and no fixed column of the table. Experiment
// property names may contain '-' too ("n - k", as OMPL's demos write): the
// reference turns it into '_' there.
void check_property_name( const std::string& name, property_set::table of )
{
   if( name.empty() ) {
      reject( "a property name is empty" );
   }
   if( !std::isalpha( static_cast< unsigned char >( name.front() ) ) ) {
      reject( "property name '" + name + "' must start with a letter" );
   }
   const bool experiments = of == property_set::table::experiments;
   for( std::size_t k = 0; k < name.size(); ++k ) {
      const char c = name[ k ];
      if( c == ' ' ) {
         if( k + 1 == name.size() || name[ k + 1 ] == ' ' ) {
            reject( "property name '" + name + "' has a trailing or double space" );
         }
      }
      else if( !( std::isalnum( static_cast< unsigned char >( c ) ) || c == '_' || ( c == '-' && experiments ) ) ) {
         reject( "property name '" + name + "' may contain only letters, digits, '_'" + ( experiments ? std::string( ", '-'" ) : std::string() ) + " and single spaces" );
      }
   }
   const std::string column = column_of( name, of );
   if( detail::is_sql_keyword( column ) ) {
      reject( "property name '" + name + "' becomes column '" + column + "', an SQL keyword the reference reader cannot use" );
   }
   namespace rs = reference_schema;
   const rs::table& fixed = of == property_set::table::runs ? rs::runs : ( of == property_set::table::progress ? rs::progress : rs::experiments );
   const std::string lower = to_lower( column );
   if( std::any_of( fixed.begin(), fixed.end(), [ & ]( const rs::column& f ) { return lower == f.name; } ) ) {
      reject( "property name '" + name + "' collides with the fixed column '" + lower + "' of table " + table_name( of ) );
   }
   if( experiments && name.compare( 0, 10, "Running on" ) == 0 ) {
      reject( "experiment property '" + name + "' would be read as the 'Running on' line" );
   }
}

const char* canonical_word( property_type t ) noexcept
{
   switch( t ) {
      case property_type::boolean:
         return "BOOLEAN";
      case property_type::integer:
         return "INTEGER";
      case property_type::real:
         return "REAL";
      case property_type::enumeration:
         return "ENUM";
      case property_type::text:
         break;
   }
   return "TEXT";
}

// "best cost REAL" -> ("best cost", "REAL"); "best cost" -> ("best cost", "").
std::pair< std::string, std::string > split_key( const std::string& key )
{
   const std::size_t space = key.rfind( ' ' );
   if( space != std::string::npos && space > 0 && is_known_type( std::string_view( key ).substr( space + 1 ) ) ) {
      return { key.substr( 0, space ), key.substr( space + 1 ) };
   }
   return { key, std::string() };
}

void check_cell_text( const std::string& text, const std::string& name )
{
   if( has_control( text ) ) {
      reject( "the value of '" + name + "' contains a newline or another control character" );
   }
   if( text.find( "; " ) != std::string::npos ) {
      reject( "the value '" + text + "' of '" + name + "' contains \"; \", the separator of run values" );
   }
}

cell text_cell( std::string text )
{
   cell c;
   c.is = text.empty() ? cell::state::missing : cell::state::text;   // an empty value is a missing value
   c.text = std::move( text );
   return c;
}

cell number_cell( double v )
{
   cell c;
   c.is = cell::state::number;
   c.real = v;
   return c;
}

bool all_digits( const std::string& s ) noexcept
{
   return std::all_of( s.begin(), s.end(), []( char d ) { return d >= '0' && d <= '9'; } );
}

// The value as a cell of a property of kind `kind`, or an exception.
cell make_cell( const property_value& v, value_kind kind, const std::string& type, const std::string& name )
{
   const bool real = v.type() == property_type::real;
   const auto wrong = [ & ]() -> cell {
      reject( "'" + name + "' is " + type + ", and " + ( real ? std::string( "a REAL" ) : "'" + v.text() + "'" ) + " is not a " + type + " value" );
   };
   switch( kind ) {
      case value_kind::boolean:
         if( real ) {
            return wrong();
         }
         if( v.text() == "0" || v.text() == "false" ) {
            return text_cell( "0" );
         }
         if( v.text() == "1" || v.text() == "true" ) {
            return text_cell( "1" );
         }
         return v.text().empty() ? cell() : wrong();
      case value_kind::integer:
         if( real || !( v.text().empty() || is_integer_text( v.text() ) ) ) {
            return wrong();
         }
         return text_cell( v.text() );
      case value_kind::enum_index:
         if( real || !all_digits( v.text() ) ) {
            return wrong();
         }
         return text_cell( v.text() );
      case value_kind::real:
         if( real ) {
            return number_cell( v.real() );
         }
         if( !v.text().empty() ) {
            const typed_value t = interpret( v.text(), value_kind::real );
            if( t.t == typed_value::tag::invalid || t.comma_decimal ) {
               return wrong();
            }
         }
         return text_cell( v.text() );
      case value_kind::text:
      case value_kind::unknown:
         break;
   }
   if( real ) {
      return number_cell( v.real() );
   }
   check_cell_text( v.text(), name );
   return text_cell( v.text() );
}

// "planner 'x'", or "the experiment" without a planner.
std::string owner_text( const std::string* planner )
{
   return planner == nullptr ? std::string( "the experiment" ) : "planner '" + *planner + "'";
}

// Finds or declares the property of `key` in `s`; returns its declaration and the
// value as a cell of its type. `planner` names the owner in messages.
std::pair< const declaration*, cell > admit( property_set& s, const std::string& key, const property_value& v, const std::string* planner )
{
   // The common case first: a property seen before, named without a type.
   auto it = s.types.find( key );
   std::string name;
   std::string word;
   if( it == s.types.end() ) {
      std::tie( name, word ) = split_key( key );
      if( !word.empty() ) {
         it = s.types.find( name );
      }
   }
   else {
      name = key;
   }
   const bool from_value = word.empty();
   if( from_value ) {
      word = canonical_word( v.type() );
   }
   const value_kind kind = kind_of_type( word );
   if( s.of == property_set::table::progress && !( kind == value_kind::boolean || kind == value_kind::integer || kind == value_kind::real ) ) {
      reject( "progress property '" + name + "' of " + owner_text( planner ) + " must be a number (BOOLEAN, INTEGER or REAL), not " + word );
   }
   if( it == s.types.end() ) {
      check_property_name( name, s.of );
      const std::string column = to_lower( column_of( name, s.of ) );
      if( const auto other = s.columns.find( column ); other != s.columns.end() ) {
         reject( "properties '" + name + "' and '" + other->second + "' of " + owner_text( planner ) + " both become column '" + column + "' of table " + table_name( s.of ) );
      }
      cell c = make_cell( v, kind, word, name );
      s.columns.emplace( column, name );
      it = s.types.emplace( name, declaration{ word, kind, from_value, s.types.size() } ).first;
      return { &it->second, std::move( c ) };
   }
   declaration& d = it->second;
   if( d.type != word ) {
      const bool widen = d.kind == value_kind::integer && d.from_value && kind == value_kind::real;
      const bool fits = from_value && v.type() == property_type::integer && ( d.kind == value_kind::real || d.kind == value_kind::enum_index );
      if( widen ) {
         d.type = word;
         d.kind = kind;
      }
      else if( !fits ) {
         reject( "property '" + name + "' of " + owner_text( planner ) + " is " + d.type + "; it cannot also be " + word );
      }
   }
   return { &d, make_cell( v, d.kind, d.type, name ) };
}

// Puts a cell into a row at its column (a missing value clears it).
void store( detail::row& r, const declaration& d, cell c )
{
   if( r.size() <= d.column ) {
      r.resize( d.column + 1 );
   }
   r[ d.column ] = std::move( c );
}

// The cell of a declaration in a row, or nullptr when the row has no value.
const cell* cell_at( const detail::row& r, const declaration& d ) noexcept
{
   return d.column < r.size() && r[ d.column ].is != cell::state::missing ? &r[ d.column ] : nullptr;
}

void append_real( std::string& out, double v, real_format f )
{
   if( std::isnan( v ) ) {
      out += "nan";   // never glibc's "-nan": the reference stores that as text
      return;
   }
   if( std::isinf( v ) ) {
      out += v > 0 ? "inf" : "-inf";
      return;
   }
   char buffer[ 64 ];
   const auto result = f == real_format::ompl ? std::to_chars( buffer, buffer + sizeof( buffer ), v, std::chars_format::general, 6 ) : std::to_chars( buffer, buffer + sizeof( buffer ), v );
   out.append( buffer, result.ptr );
}

std::string format_real( double v, real_format f )
{
   std::string out;
   append_real( out, v, f );
   return out;
}

void append_cell( std::string& out, const cell& c, real_format f )
{
   if( c.is == cell::state::number ) {
      append_real( out, c.real, f );
   }
   else {
      out += c.text;
   }
}

// "<n> <words>\n"
void append_count( std::string& out, std::size_t n, const char* words )
{
   out += std::to_string( n );
   out += ' ';
   out += words;
   out += '\n';
}

// The declarations of a property set sorted by "name TYPE", as OMPL sorts them.
std::vector< std::pair< std::string, const declaration* > > sorted( const property_set& s )
{
   std::vector< std::pair< std::string, const declaration* > > keys;
   for( const auto& [ name, d ] : s.types ) {
      keys.emplace_back( name + ' ' + d.type, &d );
   }
   std::sort( keys.begin(), keys.end(), []( const auto& a, const auto& b ) { return a.first < b.first; } );
   return keys;
}

std::string host_name()
{
   char buffer[ 256 ] = {};
   if( ::gethostname( buffer, sizeof( buffer ) - 1 ) != 0 || buffer[ 0 ] == '\0' ) {
      return "UNKNOWN";
   }
   std::string host( buffer );
   return has_space( host ) ? std::string( "UNKNOWN" ) : host;
}

std::string local_date( std::chrono::system_clock::time_point t )
{
   const std::time_t seconds = std::chrono::system_clock::to_time_t( t );
   std::tm parts{};
   ::localtime_r( &seconds, &parts );
   char buffer[ 32 ];
   const std::size_t n = std::strftime( buffer, sizeof( buffer ), "%F %T", &parts );
   return std::string( buffer, n );
}

void check_block( const std::string& text, const char* what )
{
   if( text.find( "|>>>" ) != std::string::npos ) {
      reject( std::string( "the " ) + what + " text contains '|>>>', which would end its block" );
   }
   if( text.find( '\r' ) != std::string::npos || text.find( '\0' ) != std::string::npos ) {
      reject( std::string( "the " ) + what + " text contains a carriage return or a NUL byte; use LF line ends" );
   }
}

// The reference reader ends a block only at a line that starts with "|>>>".
std::string block_text( std::string t )
{
   if( !t.empty() && t.back() != '\n' ) {
      t += '\n';
   }
   return t;
}

void check_finite( double v, const char* what )
{
   if( !std::isfinite( v ) ) {
      reject( std::string( what ) + " must be a finite number" );
   }
}

}  // namespace benchlog::detail::writing
