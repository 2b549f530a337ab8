#include "database.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>

#include "benchlog/reference_schema.hpp"
#include "benchlog/report.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/value.hpp"
#include "statistics.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

namespace {

constexpr double missing = std::numeric_limits< double >::quiet_NaN();

std::string quote_identifier( const std::string& name )
{
   std::string out = "\"";
   for( char c : name ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   out += '"';
   return out;
}

std::string lower( std::string s )
{
   for( char& c : s ) {
      if( c >= 'A' && c <= 'Z' ) {
         c = static_cast< char >( c - 'A' + 'a' );
      }
   }
   return s;
}

[[noreturn]] void fail( sqlite3* db, const std::string& path, const std::string& what )
{
   const int code = db != nullptr ? sqlite3_errcode( db ) : SQLITE_ERROR;
   const std::string message = db != nullptr ? sqlite3_errmsg( db ) : "out of memory";
   if( code == SQLITE_NOTADB ) {
      throw report_error( report_error::kind::invalid, path + ": not an SQLite database" );
   }
   throw report_error( report_error::kind::io, path + ": " + what + ": " + message );
}

class statement {
public:
   statement( sqlite3* db, const std::string& path, const std::string& sql )
      : m_db( db ),
        m_path( path )
   {
      if( sqlite3_prepare_v2( db, sql.c_str(), static_cast< int >( sql.size() ), &m_stmt, nullptr ) != SQLITE_OK ) {
         fail( db, path, "cannot read the database" );
      }
   }
   ~statement() { sqlite3_finalize( m_stmt ); }
   statement( const statement& ) = delete;
   statement& operator=( const statement& ) = delete;

   bool step()
   {
      const int rc = sqlite3_step( m_stmt );
      if( rc == SQLITE_ROW ) {
         return true;
      }
      if( rc == SQLITE_DONE ) {
         return false;
      }
      fail( m_db, m_path, "cannot read the database" );
   }

   void bind( int index, const std::string& text )
   {
      sqlite3_bind_text( m_stmt, index, text.c_str(), static_cast< int >( text.size() ), SQLITE_TRANSIENT );
   }

   [[nodiscard]] bool is_null( int col ) const { return sqlite3_column_type( m_stmt, col ) == SQLITE_NULL; }

   [[nodiscard]] std::string text( int col ) const
   {
      const auto* p = sqlite3_column_text( m_stmt, col );
      const int n = sqlite3_column_bytes( m_stmt, col );
      return p != nullptr ? std::string( reinterpret_cast< const char* >( p ), static_cast< std::size_t >( n ) ) : std::string();
   }

   [[nodiscard]] std::optional< std::string > optional_text( int col ) const
   {
      if( is_null( col ) ) {
         return std::nullopt;
      }
      return text( col );
   }

   [[nodiscard]] sqlite3_stmt* get() const { return m_stmt; }

private:
   sqlite3* m_db;
   const std::string& m_path;
   sqlite3_stmt* m_stmt = nullptr;
};

enum class cell_class { number, word_boolean, nonfinite, null, text };

// Reads one cell as a number the way the report uses it.
cell_class read_number( sqlite3_stmt* stmt, int col, double& out )
{
   out = missing;
   switch( sqlite3_column_type( stmt, col ) ) {
      case SQLITE_NULL:
         return cell_class::null;
      case SQLITE_INTEGER:
         out = static_cast< double >( sqlite3_column_int64( stmt, col ) );
         return cell_class::number;
      case SQLITE_FLOAT: {
         const double v = sqlite3_column_double( stmt, col );
         if( !is_usable( v ) ) {
            return cell_class::nonfinite;
         }
         out = v;
         return cell_class::number;
      }
      default:
         break;
   }
   const auto* p = reinterpret_cast< const char* >( sqlite3_column_text( stmt, col ) );
   // Text by the rule of benchlog merge (benchlog::read_stored_text); a comma decimal stays
   // text, counted as such (the report's note), until `benchlog migrate` repairs it.
   const stored_text v = read_stored_text( std::string_view( p != nullptr ? p : "", static_cast< std::size_t >( sqlite3_column_bytes( stmt, col ) ) ), value_kind::unknown );
   switch( v.t ) {
      case stored_text::tag::null:
         return cell_class::null;
      case stored_text::tag::nonfinite:
         return cell_class::nonfinite;
      case stored_text::tag::boolean_word:
         out = v.number;
         return cell_class::word_boolean;
      case stored_text::tag::number:
         if( !is_usable( v.number ) ) {
            return cell_class::nonfinite;
         }
         out = v.number;
         return cell_class::number;
      case stored_text::tag::comma_decimal:
      case stored_text::tag::text:
         break;
   }
   return cell_class::text;
}

bool contains( const std::string& haystack, const char* needle )
{
   return haystack.find( needle ) != std::string::npos;
}

}  // namespace

database::database( const std::string& db_path )
   : path( db_path )
{
   std::error_code ec;
   const auto status = std::filesystem::status( db_path, ec );
   if( ec || !std::filesystem::exists( status ) ) {
      throw report_error( report_error::kind::io, db_path + ": no such file" );
   }
   if( std::filesystem::is_directory( status ) ) {
      throw report_error( report_error::kind::io, db_path + ": is a directory" );
   }
   // A database is hostile input: the untrusted settings of the SQLite layer.
   try {
      m_db = sqlite::connection( db_path, sqlite::untrusted_read_only() ).release();
   }
   catch( const sqlite::error& e ) {
      if( e.code() == SQLITE_NOTADB ) {
         throw report_error( report_error::kind::invalid, db_path + ": not an SQLite database" );
      }
      throw report_error( report_error::kind::io, e.what() );
   }
   try {
      read_tables();
      read_experiments();
      read_planners();
      read_enums();
      read_runs();
      classify_attributes();
      read_progress_summary();
   }
   catch( ... ) {
      sqlite3_close( m_db );
      m_db = nullptr;
      throw;
   }
}

database::~database()
{
   sqlite3_close( m_db );
}

void database::read_tables()
{
   std::vector< std::string > names;
   {
      statement s( m_db, path, "SELECT name FROM sqlite_master WHERE type = 'table'" );
      while( s.step() ) {
         names.push_back( s.text( 0 ) );
      }
   }
   for( const auto& name : names ) {
      statement s( m_db, path, "SELECT name, type FROM pragma_table_info(?)" );
      s.bind( 1, name );
      auto& columns = m_tables[ name ];
      while( s.step() ) {
         columns.emplace_back( s.text( 0 ), s.text( 1 ) );
      }
   }
   for( const char* required : { "experiments", "plannerConfigs", "runs" } ) {
      if( m_tables.count( required ) == 0 ) {
         throw report_error( report_error::kind::invalid, path + ": not an OMPL benchmark database (no table '" + required + "'; ompl_benchmark_statistics writes experiments, plannerConfigs, runs, enums, progress)" );
      }
   }
   const auto has_column = [ & ]( const char* table, const char* column ) {
      const auto& columns = m_tables[ table ];
      return std::any_of( columns.begin(), columns.end(), [ & ]( const auto& c ) { return c.first == column; } );
   };
   for( const auto& [ table, column ] : { std::pair( "experiments", "id" ), std::pair( "plannerConfigs", "id" ), std::pair( "plannerConfigs", "name" ), std::pair( "runs", "id" ), std::pair( "runs", "experimentid" ), std::pair( "runs", "plannerid" ) } ) {
      if( !has_column( table, column ) ) {
         throw report_error( report_error::kind::invalid, path + ": not an OMPL benchmark database (table '" + table + "' has no column '" + column + "')" );
      }
   }
   has_enums_table = m_tables.count( "enums" ) > 0 && has_column( "enums", "name" ) && has_column( "enums", "value" ) && has_column( "enums", "description" );
   has_progress_table = m_tables.count( "progress" ) > 0 && has_column( "progress", "runid" ) && has_column( "progress", "time" );
}

void database::read_experiments()
{
   for( const auto& column : m_tables[ "experiments" ] ) {
      experiment_columns.push_back( column.first );
   }
   const auto index_of = [ & ]( const char* name ) -> int {
      const auto it = std::find( experiment_columns.begin(), experiment_columns.end(), name );
      return it == experiment_columns.end() ? -1 : static_cast< int >( it - experiment_columns.begin() );
   };
   for( const auto& column : experiment_columns ) {
      // The 12 columns every experiments table starts with; the benchmark parameters follow them.
      const auto& fixed = reference_schema::experiments;
      if( std::none_of( fixed.begin(), fixed.end(), [ & ]( const reference_schema::column& f ) { return column == f.name; } ) ) {
         parameter_columns.push_back( column );
      }
   }
   std::string sql = "SELECT ";
   for( std::size_t i = 0; i < experiment_columns.size(); ++i ) {
      sql += ( i > 0 ? ", " : "" ) + quote_identifier( experiment_columns[ i ] );
   }
   sql += " FROM \"experiments\" ORDER BY \"id\"";
   const int id = index_of( "id" );
   const int name = index_of( "name" );
   const int version = index_of( "version" );
   const int time_limit = index_of( "timelimit" );
   const int memory_limit = index_of( "memorylimit" );
   statement s( m_db, path, sql );
   while( s.step() ) {
      experiment_info e;
      e.id = sqlite3_column_int64( s.get(), id );
      e.name = name >= 0 && !s.is_null( name ) ? s.text( name ) : std::string();
      e.version = version >= 0 && !s.is_null( version ) ? s.text( version ) : std::string();
      e.time_limit = missing;
      e.memory_limit = missing;
      if( time_limit >= 0 ) {
         read_number( s.get(), time_limit, e.time_limit );
      }
      if( memory_limit >= 0 ) {
         read_number( s.get(), memory_limit, e.memory_limit );
      }
      for( std::size_t i = 0; i < experiment_columns.size(); ++i ) {
         e.cells.push_back( s.optional_text( static_cast< int >( i ) ) );
      }
      experiments.push_back( std::move( e ) );
   }
}

void database::read_planners()
{
   const auto& columns = m_tables[ "plannerConfigs" ];
   const bool has_settings = std::any_of( columns.begin(), columns.end(), []( const auto& c ) { return c.first == "settings"; } );
   statement s( m_db, path, std::string( "SELECT \"id\", \"name\", " ) + ( has_settings ? "\"settings\"" : "NULL" ) + " FROM \"plannerConfigs\" ORDER BY \"id\"" );
   std::map< std::string, std::size_t > by_label;
   while( s.step() ) {
      const std::string label = planner_label( s.text( 1 ) );
      auto [ it, inserted ] = by_label.emplace( label, planners.size() );
      if( inserted ) {
         planner_info p;
         p.label = label;
         p.colour = planners.size();
         planners.push_back( std::move( p ) );
      }
      auto& p = planners[ it->second ];
      p.config_ids.push_back( sqlite3_column_int64( s.get(), 0 ) );
      if( !s.is_null( 2 ) ) {
         const std::string settings = s.text( 2 );
         if( std::find( p.settings.begin(), p.settings.end(), settings ) == p.settings.end() ) {
            p.settings.push_back( settings );
         }
      }
   }
}

void database::read_enums()
{
   if( !has_enums_table ) {
      return;
   }
   statement s( m_db, path, "SELECT \"name\", \"value\", \"description\" FROM \"enums\" ORDER BY \"name\", \"value\"" );
   while( s.step() ) {
      double value = 0;
      if( read_number( s.get(), 1, value ) != cell_class::number || value != std::floor( value ) ) {
         continue;
      }
      enums[ s.text( 0 ) ].push_back( enum_value{ static_cast< std::int64_t >( value ), s.text( 2 ) } );
   }
}

void database::read_runs()
{
   std::string sql = "SELECT \"id\", \"experimentid\", \"plannerid\"";
   for( const auto& [ column, type ] : m_tables[ "runs" ] ) {
      if( column == "id" || column == "experimentid" || column == "plannerid" ) {
         continue;
      }
      run_attribute a;
      a.column = column;
      a.declared_type = type;
      attributes.push_back( std::move( a ) );
      sql += ", " + quote_identifier( column );
   }
   sql += " FROM \"runs\" ORDER BY \"id\"";

   std::map< std::int64_t, std::size_t > experiment_index;
   for( std::size_t i = 0; i < experiments.size(); ++i ) {
      experiment_index.emplace( experiments[ i ].id, i );
   }
   std::map< std::int64_t, std::size_t > planner_index;
   for( std::size_t i = 0; i < planners.size(); ++i ) {
      for( auto id : planners[ i ].config_ids ) {
         planner_index.emplace( id, i );
      }
   }
   statement s( m_db, path, sql );
   while( s.step() ) {
      const auto experiment = experiment_index.find( sqlite3_column_int64( s.get(), 1 ) );
      const auto planner = planner_index.find( sqlite3_column_int64( s.get(), 2 ) );
      if( s.is_null( 1 ) || s.is_null( 2 ) || experiment == experiment_index.end() || planner == planner_index.end() ) {
         ++orphan_runs;
         continue;
      }
      const std::int64_t id = sqlite3_column_int64( s.get(), 0 );
      m_run_index.emplace( id, run_ids.size() );
      run_ids.push_back( id );
      run_experiment.push_back( experiment->second );
      run_planner.push_back( planner->second );
      ++planners[ planner->second ].runs;
      for( std::size_t a = 0; a < attributes.size(); ++a ) {
         auto& attribute = attributes[ a ];
         double value = missing;
         switch( read_number( s.get(), static_cast< int >( a + 3 ), value ) ) {
            case cell_class::number:
               break;
            case cell_class::word_boolean:
               ++attribute.word_booleans;
               break;
            case cell_class::nonfinite:
               ++attribute.nonfinite_values;
               break;
            case cell_class::null:
               ++attribute.null_values;
               break;
            case cell_class::text:
               ++attribute.text_values;
               break;
         }
         attribute.values.push_back( value );
      }
   }
}

void database::classify_attributes()
{
   for( std::size_t a = 0; a < attributes.size(); ++a ) {
      auto& attribute = attributes[ a ];
      const std::string type = lower( attribute.declared_type );
      std::size_t numbers = 0;
      bool zero_one = true;
      for( double v : attribute.values ) {
         if( !std::isnan( v ) ) {
            ++numbers;
            zero_one = zero_one && ( v == 0 || v == 1 );
         }
      }
      if( enums.count( attribute.column ) > 0 || enums.count( attribute_label( attribute.column ) ) > 0 ) {
         attribute.kind = attribute_kind::enumeration;
      }
      else if( numbers == 0 ) {
         attribute.kind = attribute.text_values > 0 ? attribute_kind::text : attribute_kind::empty;
      }
      else if( ( contains( type, "bool" ) || attribute.word_booleans > 0 ) && zero_one ) {
         attribute.kind = attribute_kind::boolean;
      }
      else if( ( contains( type, "char" ) || contains( type, "text" ) || contains( type, "clob" ) ) && attribute.text_values > numbers ) {
         attribute.kind = attribute_kind::text;
      }
      else {
         attribute.kind = attribute_kind::numeric;
      }
      if( !solved_attribute && attribute.column == "solved" ) {
         solved_attribute = a;
      }
      if( !time_attribute && attribute.column == "time" ) {
         time_attribute = a;
      }
   }
   // Fallbacks of other producers: robowflex `success`, legacy MoveIt `total_time`.
   for( std::size_t a = 0; a < attributes.size(); ++a ) {
      if( !solved_attribute && attributes[ a ].column == "success" ) {
         solved_attribute = a;
      }
      if( !time_attribute && attributes[ a ].column == "total_time" ) {
         time_attribute = a;
      }
   }
}

void database::read_progress_summary()
{
   if( !has_progress_table ) {
      return;
   }
   for( const auto& [ column, type ] : m_tables[ "progress" ] ) {
      if( column != "runid" && column != "time" ) {
         progress_columns.push_back( column );
      }
   }
   {
      statement s( m_db, path, "SELECT COUNT(*) FROM \"progress\"" );
      if( s.step() ) {
         progress_rows = static_cast< std::size_t >( sqlite3_column_int64( s.get(), 0 ) );
      }
   }
   if( progress_rows == 0 ) {
      return;
   }
   std::map< std::int64_t, std::size_t > experiment_index;
   for( std::size_t i = 0; i < experiments.size(); ++i ) {
      experiment_index.emplace( experiments[ i ].id, i );
   }
   // Only numbers count: text sorts after every number in SQLite.
   statement s( m_db, path,
                "SELECT r.\"experimentid\", MAX(CASE WHEN typeof(p.\"time\") IN ('integer', 'real') THEN p.\"time\" END) "
                "FROM \"progress\" p JOIN \"runs\" r ON r.\"id\" = p.\"runid\" GROUP BY r.\"experimentid\"" );
   while( s.step() ) {
      const auto it = experiment_index.find( sqlite3_column_int64( s.get(), 0 ) );
      double t = missing;
      if( it != experiment_index.end() && read_number( s.get(), 1, t ) == cell_class::number ) {
         progress_max_time[ it->second ] = t;
      }
   }
}

void database::for_each_progress_row( const std::function< void( std::size_t, double, const std::vector< double >& ) >& f ) const
{
   if( progress_rows == 0 ) {
      return;
   }
   std::string sql = "SELECT \"runid\", \"time\"";
   for( const auto& column : progress_columns ) {
      sql += ", " + quote_identifier( column );
   }
   sql += " FROM \"progress\" ORDER BY \"runid\", \"time\"";
   statement s( m_db, path, sql );
   std::vector< double > values( progress_columns.size() );
   while( s.step() ) {
      const auto run = m_run_index.find( sqlite3_column_int64( s.get(), 0 ) );
      double time = missing;
      if( run == m_run_index.end() || read_number( s.get(), 1, time ) != cell_class::number ) {
         continue;
      }
      for( std::size_t c = 0; c < values.size(); ++c ) {
         read_number( s.get(), static_cast< int >( c + 2 ), values[ c ] );
      }
      f( run->second, time, values );
   }
}

double database::progress_sample_period() const
{
   if( progress_rows == 0 ) {
      return missing;
   }
   statement s( m_db, path, "SELECT \"runid\", \"time\" FROM \"progress\" ORDER BY \"runid\", \"time\" LIMIT 50000" );
   std::vector< double > gaps;
   std::int64_t last_run = 0;
   double last_time = missing;
   while( s.step() ) {
      const std::int64_t run = sqlite3_column_int64( s.get(), 0 );
      double time = missing;
      if( read_number( s.get(), 1, time ) != cell_class::number ) {
         continue;
      }
      if( run == last_run && time > last_time ) {
         gaps.push_back( time - last_time );
      }
      last_run = run;
      last_time = time;
   }
   if( gaps.empty() ) {
      return missing;
   }
   std::nth_element( gaps.begin(), gaps.begin() + static_cast< std::ptrdiff_t >( gaps.size() / 2 ), gaps.end() );
   return gaps[ gaps.size() / 2 ];
}

const run_attribute* database::find_attribute( const std::string& column ) const
{
   for( const auto& a : attributes ) {
      if( a.column == column ) {
         return &a;
      }
   }
   return nullptr;
}

}  // namespace benchlog::report::detail
