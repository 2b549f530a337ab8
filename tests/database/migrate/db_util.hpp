// Helpers of the migration tests: temporary folders, fixture databases built from
// their SQL, row dumps and the checks a Planner-Arena-style reader makes.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace benchlog::test {

namespace fs = std::filesystem;

inline std::string read_bytes( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

inline void write_bytes( const fs::path& p, const std::string& bytes )
{
   std::ofstream out( p, std::ios::binary | std::ios::trunc );
   out << bytes;
}

// A connection for the tests' own queries; throws on failure.
class db {
public:
   explicit db( const fs::path& p, bool read_only = false )
   {
      if( sqlite3_open_v2( p.c_str(), &m_db, read_only ? SQLITE_OPEN_READONLY : ( SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE ), nullptr ) != SQLITE_OK ) {
         throw std::runtime_error( "cannot open " + p.string() );
      }
   }
   ~db() { sqlite3_close_v2( m_db ); }
   db( const db& ) = delete;
   db& operator=( const db& ) = delete;
   sqlite3* get() const noexcept { return m_db; }

   void exec( const std::string& sql )
   {
      char* message = nullptr;
      if( sqlite3_exec( m_db, sql.c_str(), nullptr, nullptr, &message ) != SQLITE_OK ) {
         const std::string m = message ? message : "?";
         sqlite3_free( message );
         throw std::runtime_error( m + " in: " + sql.substr( 0, 200 ) );
      }
   }

   // Every value as "<type>:<text>" (i:1, r:0.5, t:abc, null), rows in query order.
   std::vector< std::vector< std::string > > rows( const std::string& sql )
   {
      sqlite3_stmt* s = nullptr;
      if( sqlite3_prepare_v2( m_db, sql.c_str(), -1, &s, nullptr ) != SQLITE_OK ) {
         throw std::runtime_error( std::string( sqlite3_errmsg( m_db ) ) + " in: " + sql );
      }
      std::vector< std::vector< std::string > > out;
      while( sqlite3_step( s ) == SQLITE_ROW ) {
         std::vector< std::string > row;
         for( int i = 0; i < sqlite3_column_count( s ); ++i ) {
            row.push_back( value( s, i ) );
         }
         out.push_back( std::move( row ) );
      }
      sqlite3_finalize( s );
      return out;
   }

   std::string one( const std::string& sql )
   {
      const auto r = rows( sql );
      return r.empty() || r[ 0 ].empty() ? std::string( "none" ) : r[ 0 ][ 0 ];
   }

   long long count( const std::string& sql )
   {
      sqlite3_stmt* s = nullptr;
      if( sqlite3_prepare_v2( m_db, sql.c_str(), -1, &s, nullptr ) != SQLITE_OK ) {
         throw std::runtime_error( std::string( sqlite3_errmsg( m_db ) ) + " in: " + sql );
      }
      long long n = sqlite3_step( s ) == SQLITE_ROW ? sqlite3_column_int64( s, 0 ) : -1;
      sqlite3_finalize( s );
      return n;
   }

   // (name, declared type) of a table's columns.
   std::vector< std::pair< std::string, std::string > > columns( const std::string& table )
   {
      std::vector< std::pair< std::string, std::string > > out;
      for( const auto& r : rows( "SELECT name, type FROM pragma_table_info('" + table + "') ORDER BY cid" ) ) {
         out.emplace_back( r[ 0 ].substr( 2 ), r[ 1 ].substr( 2 ) );
      }
      return out;
   }

   std::vector< std::string > column_names( const std::string& table )
   {
      std::vector< std::string > out;
      for( const auto& c : columns( table ) ) {
         out.push_back( c.first );
      }
      return out;
   }

   // The whole content of the user tables (benchlog_migrations without its times).
   std::string dump()
   {
      std::string out;
      for( const auto& t : rows( "SELECT name, sql FROM sqlite_master WHERE name NOT LIKE 'sqlite_autoindex%' ORDER BY name" ) ) {
         out += t[ 0 ] + " " + t[ 1 ] + "\n";
      }
      for( const auto& t : rows( "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name" ) ) {
         const std::string name = t[ 0 ].substr( 2 );
         const std::string select = name == "benchlog_migrations" ? "SELECT step, name, summary FROM benchlog_migrations" : "SELECT * FROM \"" + name + "\"";
         for( const auto& r : rows( select + " ORDER BY 1, 2" ) ) {
            out += name + ":";
            for( const auto& v : r ) {
               out += " " + v;
            }
            out += "\n";
         }
      }
      out += "user_version " + one( "PRAGMA user_version" ) + "\n";
      return out;
   }

   static std::string value( sqlite3_stmt* s, int i )
   {
      switch( sqlite3_column_type( s, i ) ) {
         case SQLITE_NULL:
            return "null";
         case SQLITE_INTEGER:
            return "i:" + std::to_string( sqlite3_column_int64( s, i ) );
         case SQLITE_FLOAT: {
            char buffer[ 40 ];
            std::snprintf( buffer, sizeof( buffer ), "%.17g", sqlite3_column_double( s, i ) );
            return std::string( "r:" ) + buffer;
         }
         default: {
            const auto* p = reinterpret_cast< const char* >( sqlite3_column_text( s, i ) );
            return "t:" + std::string( p ? p : "", std::size_t( sqlite3_column_bytes( s, i ) ) );
         }
      }
   }

private:
   sqlite3* m_db = nullptr;
};

inline fs::path fixture_sql( const std::string& name )
{
   return fixtures_dir() / "db" / ( name + ".sql" );
}

// Builds DIR/NAME.db from fixtures/db/NAME.sql.
inline fs::path make_fixture( const memory_dir& dir, const std::string& name )
{
   const fs::path target = dir / ( name + ".db" );
   fs::remove( target );
   db d( target );
   d.exec( read_bytes( fixture_sql( name ) ) );
   return target;
}

inline const std::vector< std::string >& fixture_names()
{
   static const std::vector< std::string > names = { "moveit-legacy", "ompl-0.14", "ompl-pre-1.0", "ompl-1.x", "moveit-script-1", "moveit-script-2" };
   return names;
}

inline std::vector< fs::path > public_databases()
{
   return files_in( shared_dir() / "corpus" / "public-db", ".db" );
}

inline std::string quoted( const std::string& name )
{
   std::string out = "\"";
   for( const char c : name ) {
      out += c == '"' ? std::string( "\"\"" ) : std::string( 1, c );
   }
   return out + "\"";
}

inline bool is_numeric_type( std::string type )
{
   for( auto& c : type ) {
      c = char( std::toupper( static_cast< unsigned char >( c ) ) );
   }
   return type == "BOOLEAN" || type == "INTEGER" || type == "INT" || type == "BIGINT" || type == "REAL" || type == "DOUBLE" || type == "ENUM";
}

// What Planner Arena (ompl/plannerarena plannerarena/database.py) relies on:
// the five tables, the 12 fixed experiment columns first (parameters from the
// 13th), runs attributes from the 4th column, progress attributes from the 3rd,
// a non-NULL text version, the status enum join, numbers in numeric columns,
// and the views.
inline void expect_planner_arena_reads( const fs::path& path )
{
   SCOPED_TRACE( path.string() );
   db d( path, true );
   for( const char* t : { "experiments", "plannerConfigs", "enums", "runs", "progress" } ) {
      EXPECT_GE( d.count( std::string( "SELECT count(*) FROM " ) + t ), 0 ) << t;
   }
   const std::vector< std::string > fixed = { "id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version", "hostname", "cpuinfo", "date", "seed", "setup" };
   const auto experiments = d.column_names( "experiments" );
   ASSERT_GE( experiments.size(), fixed.size() );
   EXPECT_EQ( std::vector< std::string >( experiments.begin(), experiments.begin() + 12 ), fixed );
   const auto runs = d.column_names( "runs" );
   ASSERT_GE( runs.size(), 3u );
   EXPECT_EQ( std::vector< std::string >( runs.begin(), runs.begin() + 3 ), ( std::vector< std::string >{ "id", "experimentid", "plannerid" } ) );
   const auto progress = d.column_names( "progress" );
   ASSERT_GE( progress.size(), 2u );
   EXPECT_EQ( std::vector< std::string >( progress.begin(), progress.begin() + 2 ), ( std::vector< std::string >{ "runid", "time" } ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM experiments WHERE version IS NULL OR typeof(version) <> 'text'" ), 0 );
   // Every run reaches its planner and its experiment.
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs INNER JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid INNER JOIN experiments ON experiments.id = runs.experimentid" ), d.count( "SELECT count(*) FROM runs" ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM progress LEFT JOIN runs ON runs.id = progress.runid WHERE runs.id IS NULL" ), 0 );
   if( std::find( runs.begin(), runs.end(), "status" ) != runs.end() && d.count( "SELECT count(*) FROM enums WHERE name = 'status'" ) > 0 ) {
      EXPECT_EQ( d.count( "SELECT count(*) FROM runs INNER JOIN enums ON enums.name = 'status' AND runs.status = enums.value" ), d.count( "SELECT count(*) FROM runs WHERE status IS NOT NULL" ) );
   }
   for( const char* table : { "experiments", "runs", "progress" } ) {
      for( const auto& [ name, type ] : d.columns( table ) ) {
         if( is_numeric_type( type ) ) {
            EXPECT_EQ( d.count( std::string( "SELECT count(*) FROM " ) + table + " WHERE typeof(" + quoted( name ) + ") = 'text'" ), 0 ) << table << "." << name << " " << type << " holds text";
         }
      }
   }
   EXPECT_EQ( d.count( "SELECT count(*) FROM sqlite_master WHERE type = 'view' AND name IN ('bestPlannerConfigsPerExperiment', 'bestPlannerConfigs')" ), 2 );
   if( std::find( runs.begin(), runs.end(), "solved" ) != runs.end() ) {
      EXPECT_GE( d.count( "SELECT count(*) FROM bestPlannerConfigs" ), 0 );
      EXPECT_GE( d.count( "SELECT count(*) FROM bestPlannerConfigsPerExperiment" ), 0 );
   }
   EXPECT_EQ( d.one( "PRAGMA integrity_check" ), "t:ok" );
   EXPECT_EQ( d.count( "SELECT count(*) FROM pragma_foreign_key_check" ), 0 );
}

}  // namespace benchlog::test
