// Layout detection: which producer wrote a database, from its tables alone.
#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "internal.hpp"

namespace benchlog::migrate {

const char* to_string( layout l ) noexcept
{
   switch( l ) {
      case layout::empty:
         return "empty";
      case layout::moveit_legacy:
         return "moveit-legacy";
      case layout::ompl_per_planner:
         return "ompl-per-planner";
      case layout::ompl_pre_1_0:
         return "ompl-pre-1.0";
      case layout::ompl_1_x:
         return "ompl-1.x";
      case layout::moveit_script:
         return "moveit-script";
      case layout::ompl_reference:
         return "ompl-reference";
      case layout::benchlog:
         return "benchlog";
      case layout::benchlog_newer:
         return "benchlog-newer";
      case layout::unknown:
         break;
   }
   return "unknown";
}

const char* describe( layout l ) noexcept
{
   switch( l ) {
      case layout::empty:
         return "an empty database (no tables)";
      case layout::moveit_legacy:
         return "MoveIt's legacy moveit_benchmark_statistics.py (2012-2016): experiments(id, name, totaltime, timelimit, hostname, date, setup), known_planner_configs and one table per planner; Planner Arena cannot read it";
      case layout::ompl_per_planner:
         return "OMPL's ompl_benchmark_statistics.py 0.9-0.14 (2010 to January 2014): planner_configs and one table per planner; Planner Arena cannot read it";
      case layout::ompl_pre_1_0:
         return "OMPL's ompl_benchmark_statistics.py of 2014 before 1.0: the five tables, experiments without version and cpuinfo";
      case layout::ompl_1_x:
         return "OMPL's ompl_benchmark_statistics.py 1.0-1.4.1 (2014-2018) or MoveIt's copy before 2019: experiments.seed INTEGER";
      case layout::moveit_script:
         return "MoveIt's moveit_benchmark_statistics.py since 2019: experiments.id ON CONFLICT REPLACE, seed INTEGER, all_experiments pseudo-experiments that duplicate every run (MoveIt 2: booleans stored as text true/false)";
      case layout::ompl_reference:
         return "OMPL's ompl_benchmark_statistics since 1.4.2: the five tables and the views, not stamped by benchlog";
      case layout::benchlog:
         return "benchlog's layout: the reference's tables and views, benchlog_logs, PRAGMA user_version";
      case layout::benchlog_newer:
         return "a layout written by a newer benchlog";
      case layout::unknown:
         break;
   }
   return "not a benchmark database layout that benchlog knows";
}

int current_version() noexcept
{
   return benchlog::sqlite::current_layout_version;
}

int exit_code( error::kind k ) noexcept
{
   return k == error::kind::io ? 3 : 1;
}

bool is_sqlite_file( const std::string& path )
{
   return benchlog::sqlite::is_sqlite_file( path );
}

namespace detail {

bool iequals( std::string_view a, std::string_view b ) noexcept
{
   return a.size() == b.size() && std::equal( a.begin(), a.end(), b.begin(), []( char x, char y ) { return std::tolower( static_cast< unsigned char >( x ) ) == std::tolower( static_cast< unsigned char >( y ) ); } );
}

std::string upper( std::string_view s )
{
   std::string out( s );
   for( char& c : out ) {
      c = char( std::toupper( static_cast< unsigned char >( c ) ) );
   }
   return out;
}

bool contains_column( const std::vector< column_info >& columns, std::string_view name ) noexcept
{
   return std::any_of( columns.begin(), columns.end(), [ & ]( const column_info& c ) { return iequals( c.name, name ); } );
}

const current_columns& current()
{
   static const current_columns columns = [] {
      const connection db( ":memory:" );
      benchlog::sqlite::create_schema( db.get() );
      current_columns c;
      c.experiments = table_columns( db.get(), "experiments" );
      c.runs = table_columns( db.get(), "runs" );
      c.progress = table_columns( db.get(), "progress" );
      return c;
   }();
   return columns;
}

void create_current_tables( sqlite3* db )
{
   const int version = user_version( db );
   benchlog::sqlite::create_schema( db );
   exec( db, "PRAGMA user_version = " + std::to_string( version ) );
}

}  // namespace detail

namespace {

using namespace detail;

bool has( const std::vector< std::string >& tables, std::string_view name )
{
   return std::any_of( tables.begin(), tables.end(), [ & ]( const std::string& t ) { return iequals( t, name ); } );
}

bool starts_with_columns( const std::vector< column_info >& actual, const std::vector< column_info >& expected, bool with_types )
{
   if( actual.size() < expected.size() ) {
      return false;
   }
   for( std::size_t i = 0; i < expected.size(); ++i ) {
      if( !iequals( actual[ i ].name, expected[ i ].name ) || ( with_types && !iequals( actual[ i ].type, expected[ i ].type ) ) ) {
         return false;
      }
   }
   return true;
}

std::string names_of( const std::vector< column_info >& columns, std::size_t count )
{
   std::string out;
   for( std::size_t i = 0; i < columns.size() && i < count; ++i ) {
      out += ( i == 0 ? "" : ", " ) + columns[ i ].name;
   }
   return out;
}

}  // namespace

detected_layout detect( sqlite3* db )
try {
   detected_layout d;
   d.user_version = user_version( db );
   const std::vector< std::string > tables = table_names( db );
   d.partially_migrated = has( tables, migrations_table );
   if( d.user_version > current_version() ) {
      d.kind = layout::benchlog_newer;
      d.notes.push_back( "PRAGMA user_version is " + std::to_string( d.user_version ) + "; this benchlog knows layouts up to " + std::to_string( current_version() ) );
      d.partially_migrated = false;
      return d;
   }
   if( tables.empty() ) {
      d.kind = layout::empty;
      d.partially_migrated = false;
      return d;
   }
   const bool five = has( tables, "experiments" ) && has( tables, "plannerConfigs" ) && has( tables, "enums" ) && has( tables, "runs" ) && has( tables, "progress" );
   if( has( tables, "experiments" ) && !has( tables, "runs" ) && has( tables, "known_planner_configs" ) ) {
      d.kind = layout::moveit_legacy;
   }
   else if( has( tables, "experiments" ) && !has( tables, "runs" ) && has( tables, "planner_configs" ) ) {
      d.kind = layout::ompl_per_planner;
   }
   else if( five ) {
      const auto experiments = table_columns( db, "experiments" );
      const auto runs = table_columns( db, "runs" );
      const auto progress = table_columns( db, "progress" );
      const auto& now = current();
      if( !starts_with_columns( runs, now.runs, false ) ) {
         d.kind = layout::unknown;
         d.notes.push_back( "runs starts with (" + names_of( runs, 3 ) + "), not (id, experimentid, plannerid)" );
         return d;
      }
      if( !starts_with_columns( progress, now.progress, false ) ) {
         d.kind = layout::unknown;
         d.notes.push_back( "progress starts with (" + names_of( progress, 2 ) + "), not (runid, time)" );
         return d;
      }
      if( !contains_column( experiments, "id" ) || !contains_column( experiments, "name" ) ) {
         d.kind = layout::unknown;
         d.notes.push_back( "experiments has no id or name column" );
         return d;
      }
      const std::string sql = upper( create_sql( db, "experiments" ).value_or( "" ) );
      const bool on_conflict = sql.find( "ON CONFLICT" ) != std::string::npos;
      const bool current_experiments = starts_with_columns( experiments, now.experiments, true ) && !on_conflict && sql.find( "AUTOINCREMENT" ) != std::string::npos;
      if( d.user_version == current_version() ) {
         if( current_experiments && has( tables, logs_table ) ) {
            d.kind = layout::benchlog;
            d.partially_migrated = false;
            return d;
         }
         d.notes.push_back( "PRAGMA user_version is " + std::to_string( d.user_version ) + " but the tables are not those of that layout" );
      }
      auto seed = std::find_if( experiments.begin(), experiments.end(), []( const column_info& c ) { return iequals( c.name, "seed" ); } );
      if( on_conflict ) {
         d.kind = layout::moveit_script;
      }
      else if( !contains_column( experiments, "version" ) || !contains_column( experiments, "cpuinfo" ) ) {
         d.kind = layout::ompl_pre_1_0;
      }
      else if( seed != experiments.end() && iequals( seed->type, "INTEGER" ) ) {
         d.kind = layout::ompl_1_x;
      }
      else {
         d.kind = layout::ompl_reference;
      }
      if( !current_experiments && d.kind == layout::ompl_reference ) {
         d.notes.push_back( "experiments does not start with the 12 columns of the reference, in its order and types" );
      }
   }
   else {
      d.kind = layout::unknown;
      std::string missing;
      for( const char* t : { "experiments", "plannerConfigs", "enums", "runs", "progress" } ) {
         if( !has( tables, t ) ) {
            missing += std::string( missing.empty() ? "" : ", " ) + t;
         }
      }
      d.notes.push_back( "no table " + missing );
      d.partially_migrated = false;
   }
   return d;
}
catch( ... ) {
   rethrow( "" );
}

detected_layout detect_file( const std::string& path )
{
   const connection db = open_database( path, open_mode::read_only );
   return detect( db.get() );
}

}  // namespace benchlog::migrate
