// The writer API: records what an outside planner library measured and formats
// it in OMPL's layout (Benchmark::saveResultsToStream), then checks the text with
// the validator before anyone sees it.
#include "benchlog/log_writer.hpp"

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

#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "sql_words.hpp"

namespace benchlog {

namespace detail {

// A recorded value: a double formatted when the log is written (the format is a
// setting of the writer), or its final text.
struct cell {
   enum class state : unsigned char { missing, number, text };
   state is = state::missing;
   double real = 0.0;
   std::string text;
};

struct declaration {
   std::string type;         // the type word
   value_kind kind = value_kind::unknown;
   bool from_value = true;   // typed by a value, not by a "name TYPE" key: INTEGER may widen to REAL
   std::size_t column = 0;   // where rows keep its value
};

// The properties of one table section (a planner's runs, its progress, the
// experiment) with the database columns they become, to catch collisions early.
struct property_set {
   enum class table { runs, progress, experiments };
   table of = table::runs;
   std::map< std::string, declaration > types;    // by name
   std::map< std::string, std::string > columns;  // lower-case column -> name
};

// Values by declaration::column; a row is as long as the columns it has seen.
using row = std::vector< cell >;

struct progress_sample {
   double time = 0.0;
   row values;
};

struct run_data {
   row values;
   std::vector< progress_sample > progress;
};

struct planner_data {
   std::string name;
   std::map< std::string, cell > parameters;
   property_set run_properties;
   property_set progress_properties;
   std::vector< run_data > runs;
};

struct writer_data {
   std::string experiment;
   std::string library = "UNKNOWN";
   std::string version = "0.0.0";
   std::string host;
   std::string date;
   property_set experiment_properties;
   row experiment_values;
   std::string setup;
   std::string cpuinfo;
   std::uint64_t seed = 0;
   double time_limit = 0.0;
   double memory_limit = 0.0;
   std::optional< std::uint64_t > run_count;
   std::optional< double > total_time;
   std::vector< std::pair< std::string, std::vector< std::string > > > enums;
   real_format reals = real_format::ompl;
   std::chrono::steady_clock::time_point created = std::chrono::steady_clock::now();
   std::vector< std::unique_ptr< planner_data > > planners;
};

}  // namespace detail

namespace {

using detail::cell;
using detail::declaration;
using detail::property_set;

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

std::string to_lower( std::string s )
{
   for( char& c : s ) {
      c = char( std::tolower( static_cast< unsigned char >( c ) ) );
   }
   return s;
}

// The column the reference reader makes of a name: words joined by '_' in runs
// and progress, run together with '-' -> '_' in experiments.
std::string column_of( const std::string& name, property_set::table of )
{
   std::string out;
   for( char c : name ) {
      if( c == ' ' ) {
         if( of != property_set::table::experiments ) {
            out += '_';
         }
         continue;
      }
      out += c == '-' ? '_' : c;
   }
   return out;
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
   static const std::vector< std::string > runs = { "id", "experimentid", "plannerid" };
   static const std::vector< std::string > progress = { "runid", "time" };
   static const std::vector< std::string > fixed_experiments = { "id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version", "hostname", "cpuinfo", "date", "seed", "setup" };
   const auto& fixed = of == property_set::table::runs ? runs : ( of == property_set::table::progress ? progress : fixed_experiments );
   const std::string lower = to_lower( column );
   if( std::find( fixed.begin(), fixed.end(), lower ) != fixed.end() ) {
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

}  // namespace

const char* type_word( property_type type ) noexcept
{
   return canonical_word( type );
}

const std::vector< std::string >& planner_status_descriptions()
{
   static const std::vector< std::string > descriptions = {
      "Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout", "Approximate solution", "Exact solution", "Crash", "Unknown status", "Unknown status",
   };
   return descriptions;
}

property_value property_value::enum_index( std::size_t index )
{
   property_value v( planner_status::unknown );
   v.m_text = std::to_string( index );
   return v;
}

// run_recorder

run_recorder& run_recorder::set( const std::string& name, const property_value& value )
{
   auto [ declared, c ] = admit( m_planner->run_properties, name, value, &m_planner->name );
   store( m_planner->runs.at( m_index ).values, *declared, std::move( c ) );
   return *this;
}

run_recorder& run_recorder::set( property_list properties )
{
   for( const auto& [ name, value ] : properties ) {
      set( name, value );
   }
   return *this;
}

run_recorder& run_recorder::set( const property_vector& properties )
{
   for( const auto& [ name, value ] : properties ) {
      set( name, value );
   }
   return *this;
}

run_recorder& run_recorder::set_status( planner_status status )
{
   return set( "status", status );
}

run_recorder& run_recorder::add_progress( double time, property_list values )
{
   return add_progress( time, property_vector( values.begin(), values.end() ) );
}

run_recorder& run_recorder::add_progress( double time, const property_vector& values )
{
   if( !std::isfinite( time ) ) {
      reject( "a progress sample of " + owner_text( &m_planner->name ) + " has a time that is not finite" );
   }
   auto& run = m_planner->runs.at( m_index );
   if( !run.progress.empty() && !( time > run.progress.back().time ) ) {
      reject( "progress samples of a run of " + owner_text( &m_planner->name ) + " must come in increasing time" );
   }
   detail::progress_sample sample;
   sample.time = time;
   for( const auto& [ key, value ] : values ) {
      auto [ declared, c ] = admit( m_planner->progress_properties, key, value, &m_planner->name );
      store( sample.values, *declared, std::move( c ) );
   }
   run.progress.push_back( std::move( sample ) );
   return *this;
}

// planner_recorder

planner_recorder& planner_recorder::set_parameter( const std::string& name, const property_value& value )
{
   check_line( name, "a parameter name" );
   if( name.find( " = " ) != std::string::npos ) {
      reject( "parameter name '" + name + "' contains \" = \"" );
   }
   if( has_control( value.text() ) ) {
      reject( "the value of parameter '" + name + "' contains a newline or another control character" );
   }
   cell c = value.type() == property_type::real ? number_cell( value.real() ) : cell{ cell::state::text, 0.0, value.text() };
   m_planner->parameters[ name ] = std::move( c );
   return *this;
}

planner_recorder& planner_recorder::declare_progress_property( const std::string& name, property_type type )
{
   return declare_progress_property( name + ' ' + type_word( type ) );
}

planner_recorder& planner_recorder::declare_progress_property( const std::string& name_and_type )
{
   const auto [ name, word ] = split_key( name_and_type );
   if( word.empty() ) {
      reject( "progress property '" + name_and_type + "' needs its type, as in 'best cost REAL'" );
   }
   const property_value zero = kind_of_type( word ) == value_kind::real ? property_value( 0.0 ) : property_value( 0 );
   admit( m_planner->progress_properties, name_and_type, zero, &m_planner->name );
   return *this;
}

run_recorder planner_recorder::add_run()
{
   m_planner->runs.emplace_back();
   return run_recorder( m_planner, m_planner->runs.size() - 1 );
}

run_recorder planner_recorder::add_run( property_list properties )
{
   return add_run( property_vector( properties.begin(), properties.end() ) );
}

run_recorder planner_recorder::add_run( const property_vector& properties )
{
   run_recorder run = add_run();
   try {
      run.set( properties );
   }
   catch( ... ) {
      m_planner->runs.pop_back();   // no half-recorded run
      throw;
   }
   return run;
}

run_recorder planner_recorder::run( std::size_t index ) const
{
   if( index >= m_planner->runs.size() ) {
      throw std::out_of_range( "benchlog::log_writer: planner '" + m_planner->name + "' has no run " + std::to_string( index ) );
   }
   return run_recorder( m_planner, index );
}

const std::string& planner_recorder::name() const noexcept
{
   return m_planner->name;
}

std::size_t planner_recorder::run_count() const noexcept
{
   return m_planner->runs.size();
}

// log_writer

log_writer::log_writer( std::string experiment_name ) : m( std::make_unique< detail::writer_data >() )
{
   check_line( experiment_name, "the experiment name" );
   m->experiment = std::move( experiment_name );
   m->experiment_properties.of = property_set::table::experiments;
   m->host = host_name();
   m->date = local_date( std::chrono::system_clock::now() );
   m->enums.emplace_back( "status", planner_status_descriptions() );
}

log_writer::~log_writer() = default;
log_writer::log_writer( log_writer&& ) noexcept = default;
log_writer& log_writer::operator=( log_writer&& ) noexcept = default;

log_writer& log_writer::set_library( std::string name, std::string version )
{
   if( name.empty() || has_space( name ) ) {
      reject( "library name '" + name + "' must be one word: the reference reader takes the first word of the version line" );
   }
   if( has_space( version ) ) {
      reject( "version '" + version + "' must not contain whitespace: the reference reader keeps only its last word" );
   }
   m->library = std::move( name );
   m->version = std::move( version );
   return *this;
}

log_writer& log_writer::set_host( std::string host )
{
   if( host.empty() || has_space( host ) ) {
      reject( "host name '" + host + "' must be one word: the reference reader keeps only the last word" );
   }
   m->host = std::move( host );
   return *this;
}

log_writer& log_writer::set_start_time( std::chrono::system_clock::time_point start )
{
   m->date = local_date( start );
   return *this;
}

log_writer& log_writer::set_date( std::string date )
{
   check_line( date, "the date" );
   m->date = std::move( date );
   return *this;
}

log_writer& log_writer::set_property( const std::string& name, const property_value& value )
{
   // Checked before the property is declared: a rejected call leaves no trace.
   if( value.type() != property_type::real && value.text().empty() ) {
      reject( "experiment property '" + name + "' has an empty value" );
   }
   if( value.text().find( " = " ) != std::string::npos ) {
      reject( "the value of experiment property '" + name + "' contains \" = \", which the reference reader splits on" );
   }
   auto [ declared, c ] = admit( m->experiment_properties, name, value, nullptr );
   store( m->experiment_values, *declared, std::move( c ) );
   return *this;
}

log_writer& log_writer::set_setup( std::string text )
{
   check_block( text, "setup" );
   m->setup = block_text( std::move( text ) );
   return *this;
}

log_writer& log_writer::set_cpuinfo( std::string text )
{
   check_block( text, "cpuinfo" );
   m->cpuinfo = block_text( std::move( text ) );
   return *this;
}

log_writer& log_writer::set_seed( std::uint64_t seed )
{
   m->seed = seed;
   return *this;
}

log_writer& log_writer::set_time_limit( double seconds )
{
   check_finite( seconds, "the time limit" );
   m->time_limit = seconds;
   return *this;
}

log_writer& log_writer::set_memory_limit( double megabytes )
{
   check_finite( megabytes, "the memory limit" );
   m->memory_limit = megabytes;
   return *this;
}

log_writer& log_writer::set_run_count( std::uint64_t runs )
{
   m->run_count = runs;
   return *this;
}

log_writer& log_writer::set_total_time( double seconds )
{
   check_finite( seconds, "the total time" );
   m->total_time = seconds;
   return *this;
}

log_writer& log_writer::set_enum( const std::string& name, std::vector< std::string > descriptions )
{
   check_property_name( name, property_set::table::runs );
   if( descriptions.empty() ) {
      reject( "enum '" + name + "' has no descriptions" );
   }
   std::string line = name;
   for( const auto& d : descriptions ) {
      check_line( d, "an enum description" );
      if( d.find( '|' ) != std::string::npos ) {
         reject( "enum description '" + d + "' of '" + name + "' contains '|', the separator of enum values" );
      }
      line += '|' + d;
   }
   // "<token> planners" would be read as the planner count.
   constexpr std::string_view planners = " planners";
   if( line.size() > planners.size() && line.compare( line.size() - planners.size(), planners.size(), planners ) == 0 && line.find( ' ' ) == line.size() - planners.size() ) {
      reject( "enum '" + name + "' would be read as the '<n> planners' line" );
   }
   for( auto& e : m->enums ) {
      if( e.first == name ) {
         e.second = std::move( descriptions );
         return *this;
      }
   }
   m->enums.emplace_back( name, std::move( descriptions ) );
   return *this;
}

log_writer& log_writer::set_real_format( real_format format )
{
   m->reals = format;
   return *this;
}

planner_recorder log_writer::add_planner( std::string name, property_list parameters )
{
   return add_planner( std::move( name ), property_vector( parameters.begin(), parameters.end() ) );
}

planner_recorder log_writer::add_planner( std::string name, const property_vector& parameters )
{
   check_line( name, "the planner name" );
   if( name == "." ) {
      reject( "the planner name '.' would end the planner block" );
   }
   auto data = std::make_unique< detail::planner_data >();
   data->name = std::move( name );
   data->run_properties.of = property_set::table::runs;
   data->progress_properties.of = property_set::table::progress;
   planner_recorder planner( data.get() );
   for( const auto& [ key, value ] : parameters ) {
      planner.set_parameter( key, value );
   }
   m->planners.push_back( std::move( data ) );
   return planner;
}

std::size_t log_writer::planner_count() const noexcept
{
   return m->planners.size();
}

std::string log_writer::to_string() const
{
   const real_format f = m->reals;
   const double seconds_since_start = std::chrono::duration< double >( std::chrono::steady_clock::now() - m->created ).count();

   // What needs the whole experiment: every ENUM value inside its enum.
   std::map< std::string, std::size_t > enum_sizes;
   for( const auto& [ name, descriptions ] : m->enums ) {
      enum_sizes[ name ] = descriptions.size();
   }
   for( const auto& p : m->planners ) {
      for( const auto& [ name, d ] : p->run_properties.types ) {
         if( d.kind != value_kind::enum_index ) {
            continue;
         }
         const auto size = enum_sizes.find( name );
         if( size == enum_sizes.end() ) {
            reject( "ENUM property '" + name + "' of planner '" + p->name + "' has no enum: declare it with set_enum( \"" + name + "\", { ... } )" );
         }
         for( const auto& r : p->runs ) {
            const cell* c = cell_at( r.values, d );
            if( c != nullptr && ( c->text.size() > 9 || std::stoul( c->text ) >= size->second ) ) {
               reject( "value " + c->text + " of ENUM property '" + name + "' of planner '" + p->name + "' is outside its enum of " + std::to_string( size->second ) + " values" );
            }
         }
      }
   }

   std::string out;
   out += m->library;
   out += " version ";   // "OMPL version " when the version is empty, as OMPL 1.5 writes it
   out += m->version;
   out += "\nExperiment ";
   out += m->experiment;
   out += '\n';
   const auto experiment_properties = sorted( m->experiment_properties );
   append_count( out, experiment_properties.size(), "experiment properties" );
   for( const auto& [ key, d ] : experiment_properties ) {
      out += key;
      out += " = ";
      append_cell( out, m->experiment_values.at( d->column ), f );
      out += '\n';
   }
   out += "Running on ";
   out += m->host;
   out += "\nStarting at ";
   out += m->date;
   out += "\n<<<|\n";
   out += m->setup;
   out += "|>>>\n<<<|\n";
   out += m->cpuinfo;
   out += "|>>>\n";
   out += std::to_string( m->seed );
   out += " is the random seed\n";
   append_real( out, m->time_limit, f );
   out += " seconds per run\n";
   append_real( out, m->memory_limit, f );
   out += " MB per run\n";
   std::size_t most_runs = 0;
   for( const auto& p : m->planners ) {
      most_runs = std::max( most_runs, p->runs.size() );
   }
   out += std::to_string( m->run_count ? *m->run_count : most_runs );
   out += " runs per planner\n";
   append_real( out, m->total_time ? *m->total_time : seconds_since_start, f );
   out += " seconds spent to collect the data\n";
   append_count( out, m->enums.size(), m->enums.size() == 1 ? "enum type" : "enum types" );
   for( const auto& [ name, descriptions ] : m->enums ) {
      out += name;
      for( const auto& d : descriptions ) {
         out += '|';
         out += d;
      }
      out += '\n';
   }
   append_count( out, m->planners.size(), "planners" );

   for( const auto& p : m->planners ) {
      out += p->name;
      out += '\n';
      append_count( out, p->parameters.size(), "common properties" );
      for( const auto& [ name, value ] : p->parameters ) {
         out += name;
         out += " = ";
         append_cell( out, value, f );
         out += '\n';
      }
      const auto properties = sorted( p->run_properties );
      append_count( out, properties.size(), "properties for each run" );
      for( const auto& key : properties ) {
         out += key.first;
         out += '\n';
      }
      append_count( out, p->runs.size(), "runs" );
      for( const auto& r : p->runs ) {
         for( const auto& key : properties ) {
            if( const cell* c = cell_at( r.values, *key.second ) ) {
               append_cell( out, *c, f );
            }
            out += "; ";
         }
         out += '\n';
      }

      const bool any_sample = std::any_of( p->runs.begin(), p->runs.end(), []( const detail::run_data& r ) { return !r.progress.empty(); } );
      if( any_sample || !p->progress_properties.types.empty() ) {
         property_set progress = p->progress_properties;
         const declaration* time = &progress.types.emplace( "time", declaration{ "REAL", value_kind::real, false, progress.types.size() } ).first->second;
         const auto names = sorted( progress );
         append_count( out, names.size(), "progress properties for each run" );
         for( const auto& key : names ) {
            out += key.first;
            out += '\n';
         }
         append_count( out, p->runs.size(), "runs" );
         for( const auto& r : p->runs ) {
            std::string previous_time;
            for( const auto& sample : r.progress ) {
               // Two times that format alike would be one database key: keep them apart.
               std::string t = format_real( sample.time, f );
               if( t == previous_time ) {
                  t = format_real( sample.time, real_format::shortest );
               }
               for( const auto& key : names ) {
                  if( key.second == time ) {
                     out += t;
                  }
                  else if( const cell* c = cell_at( sample.values, *key.second ) ) {
                     append_cell( out, *c, f );
                  }
                  out += ',';
               }
               out += ';';
               previous_time = std::move( t );
            }
            out += '\n';
         }
      }
      out += ".\n";
   }

   // The last line of defence: what the validator rejects, or what would not
   // merge, is never written.
   const validation_report report = validate_string( out, "<log_writer>" );
   for( const auto& d : report.diagnostics ) {
      if( d.is_error() || info( d.id ).breaks == impact::merge ) {
         reject( "the log would be rejected: line " + std::to_string( d.pos.line ) + ": " + d.message + " [" + std::string( code_text( d.id ) ) + "]" );
      }
   }
   return out;
}

void log_writer::write( std::ostream& out ) const
{
   const std::string log = to_string();
   out.write( log.data(), static_cast< std::streamsize >( log.size() ) );
   if( !out ) {
      throw std::runtime_error( "benchlog::log_writer: cannot write the log to the stream" );
   }
}

void log_writer::write_file( const std::string& path ) const
{
   const std::string log = to_string();
   const std::size_t slash = path.rfind( '/' );
   const std::string dir = slash == std::string::npos ? std::string( "." ) : path.substr( 0, slash + 1 );
   const std::string base = slash == std::string::npos ? path : path.substr( slash + 1 );
   // A fresh name beside the target, created exclusively, so that the rename is atomic.
   std::random_device entropy;
   std::string temp;
   int fd = -1;
   for( int attempt = 0; attempt < 16 && fd < 0; ++attempt ) {
      char suffix[ 16 ];
      std::snprintf( suffix, sizeof( suffix ), "%08x", entropy() );
      temp = ( slash == std::string::npos ? std::string() : dir ) + "." + base + ".tmp-" + suffix;
      fd = ::open( temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666 );
      if( fd < 0 && errno != EEXIST ) {
         break;
      }
   }
   if( fd < 0 ) {
      throw std::runtime_error( "benchlog::log_writer: cannot create a file in " + dir + ": " + std::strerror( errno ) );
   }
   const auto fail = [ & ]( const std::string& what ) {
      const int error = errno;
      ::close( fd );
      std::remove( temp.c_str() );
      throw std::runtime_error( "benchlog::log_writer: cannot write " + what + ": " + std::strerror( error ) );
   };
   std::size_t done = 0;
   while( done < log.size() ) {
      const ssize_t n = ::write( fd, log.data() + done, log.size() - done );
      if( n < 0 ) {
         if( errno == EINTR ) {
            continue;
         }
         fail( path );
      }
      done += std::size_t( n );
   }
   // Durable before visible: the rename must not expose an unwritten file.
   if( ::fsync( fd ) != 0 ) {
      fail( path );
   }
   if( ::close( fd ) != 0 ) {
      const int error = errno;
      std::remove( temp.c_str() );
      throw std::runtime_error( "benchlog::log_writer: cannot write " + path + ": " + std::strerror( error ) );
   }
   if( std::rename( temp.c_str(), path.c_str() ) != 0 ) {
      const int error = errno;
      std::remove( temp.c_str() );
      throw std::runtime_error( "benchlog::log_writer: cannot create " + path + ": " + std::strerror( error ) );
   }
}

}  // namespace benchlog
