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

database::database( const std::string& db_path, const load_options& options )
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
      read_runs( options );
      classify_attributes();
      if( options.progress ) {
         read_progress_summary();
      }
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

void database::read_runs( const load_options& options )
{
   std::vector< bool > keep = options.experiments ? options.experiments( *this ) : std::vector< bool >();
   if( keep.size() != experiments.size() ) {
      keep.assign( experiments.size(), true );
   }
   std::string sql = "SELECT \"id\", \"experimentid\", \"plannerid\"";
   for( const auto& [ column, type ] : m_tables[ "runs" ] ) {
      if( column == "id" || column == "experimentid" || column == "plannerid" ) {
         continue;
      }
      run_attribute a;
      a.column = column;
      a.declared_type = type;
      a.values_kept = !options.values || options.values( column );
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
   // Every run kept: each column sized once (growing 30 vectors by doubling held up
   // to twice their size at the peak).
   if( std::all_of( keep.begin(), keep.end(), []( bool k ) { return k; } ) ) {
      statement count( m_db, path, "SELECT count(*) FROM \"runs\"" );
      const auto n = count.step() ? static_cast< std::size_t >( std::max< std::int64_t >( 0, sqlite3_column_int64( count.get(), 0 ) ) ) : 0;
      run_ids.reserve( n );
      run_experiment.reserve( n );
      run_planner.reserve( n );
      for( auto& a : attributes ) {
         if( a.values_kept ) {
            a.values.reserve( n );
         }
      }
   }
   statement s( m_db, path, sql );
   while( s.step() ) {
      const auto experiment = experiment_index.find( sqlite3_column_int64( s.get(), 1 ) );
      const auto planner = planner_index.find( sqlite3_column_int64( s.get(), 2 ) );
      if( s.is_null( 1 ) || s.is_null( 2 ) || experiment == experiment_index.end() || planner == planner_index.end() ) {
         if( !s.is_null( 1 ) && experiment != experiment_index.end() && options.progress ) {
            m_orphan_experiment_runs.emplace_back( sqlite3_column_int64( s.get(), 0 ), experiment->second );
         }
         ++orphan_runs;
         continue;
      }
      ++planners[ planner->second ].runs;
      const bool kept = keep[ experiment->second ];
      if( kept ) {
         const std::int64_t id = sqlite3_column_int64( s.get(), 0 );
         m_ids_sorted = m_ids_sorted && ( run_ids.empty() || run_ids.back() < id ) && sqlite3_column_type( s.get(), 0 ) == SQLITE_INTEGER;
         run_ids.push_back( id );
         run_experiment.push_back( experiment->second );
         run_planner.push_back( planner->second );
      }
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
         if( !std::isnan( value ) ) {
            ++attribute.numbers;
            attribute.zero_one = attribute.zero_one && ( value == 0 || value == 1 );
         }
         if( kept && attribute.values_kept ) {
            attribute.values.push_back( value );
         }
      }
   }
}

std::optional< std::size_t > database::run_index( std::int64_t id, std::size_t& cursor ) const
{
   if( !m_ids_sorted ) {
      const auto it = m_run_index.find( id );
      return it == m_run_index.end() ? std::nullopt : std::optional< std::size_t >( it->second );
   }
   if( cursor >= run_ids.size() || run_ids[ cursor ] > id ) {
      cursor = static_cast< std::size_t >( std::lower_bound( run_ids.begin(), run_ids.end(), id ) - run_ids.begin() );
   }
   while( cursor < run_ids.size() && run_ids[ cursor ] < id ) {
      if( run_ids[ std::min( cursor + 8, run_ids.size() - 1 ) ] < id ) {   // a jump: search
         cursor = static_cast< std::size_t >( std::lower_bound( run_ids.begin() + static_cast< std::ptrdiff_t >( cursor ), run_ids.end(), id ) - run_ids.begin() );
         break;
      }
      ++cursor;
   }
   if( cursor < run_ids.size() && run_ids[ cursor ] == id ) {
      return cursor;
   }
   return std::nullopt;
}

void database::classify_attributes()
{
   if( !m_ids_sorted ) {
      for( std::size_t r = 0; r < run_ids.size(); ++r ) {
         m_run_index.emplace( run_ids[ r ], r );
      }
   }
   std::sort( m_orphan_experiment_runs.begin(), m_orphan_experiment_runs.end() );
   for( std::size_t a = 0; a < attributes.size(); ++a ) {
      auto& attribute = attributes[ a ];
      const std::string type = lower( attribute.declared_type );
      const std::size_t numbers = attribute.numbers;
      const bool zero_one = attribute.zero_one;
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
   // Only numbers count: text sorts after every number in SQLite. Per run first (the
   // primary key (runid, time) covers it: no table row is read), then per experiment
   // here: a join with runs grouped by experiment sorted every progress row.
   statement s( m_db, path, "SELECT \"runid\", MAX(CASE WHEN typeof(\"time\") IN ('integer', 'real') THEN \"time\" END) FROM \"progress\" GROUP BY \"runid\"" );
   std::size_t cursor = 0;
   while( s.step() ) {
      double t = missing;
      if( sqlite3_column_type( s.get(), 0 ) != SQLITE_INTEGER || read_number( s.get(), 1, t ) != cell_class::number ) {
         continue;
      }
      const std::int64_t id = sqlite3_column_int64( s.get(), 0 );
      std::optional< std::size_t > experiment;
      if( const auto run = run_index( id, cursor ) ) {
         experiment = run_experiment[ *run ];
      }
      else {
         const auto it = std::lower_bound( m_orphan_experiment_runs.begin(), m_orphan_experiment_runs.end(), std::pair< std::int64_t, std::size_t >( id, 0 ) );
         if( it != m_orphan_experiment_runs.end() && it->first == id ) {
            experiment = it->second;
         }
      }
      if( experiment ) {
         auto [ entry, added ] = progress_max_time.emplace( *experiment, t );
         if( !added && t > entry->second ) {
            entry->second = t;
         }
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
   std::size_t cursor = 0;
   while( s.step() ) {
      const auto run = sqlite3_column_type( s.get(), 0 ) == SQLITE_INTEGER ? run_index( sqlite3_column_int64( s.get(), 0 ), cursor ) : std::nullopt;
      double time = missing;
      if( !run || read_number( s.get(), 1, time ) != cell_class::number ) {
         continue;
      }
      for( std::size_t c = 0; c < values.size(); ++c ) {
         read_number( s.get(), static_cast< int >( c + 2 ), values[ c ] );
      }
      f( *run, time, values );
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
