// Databases for the serve tests: the fixtures' SQL dumps loaded into SQLite files,
// hostile databases, and an oracle that runs SQL on them.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace benchlog::serve::test {

namespace fs = std::filesystem;

// One folder for the whole program (temp_dir.hpp): the fixture databases are built once.
inline const benchlog::test::temp_dir program_scratch( "benchlog-serve-test" );

inline const fs::path& temp_dir() { return program_scratch.path(); }

inline void exec( const fs::path& db, const std::string& sql )
{
   sqlite3* h = nullptr;
   ASSERT_EQ( sqlite3_open( db.c_str(), &h ), SQLITE_OK );
   char* error = nullptr;
   const int rc = sqlite3_exec( h, sql.c_str(), nullptr, nullptr, &error );
   const std::string message = error ? error : "";
   sqlite3_free( error );
   sqlite3_close( h );
   ASSERT_EQ( rc, SQLITE_OK ) << message;
}

// A database from fixtures/db/NAME.sql (built once per test run).
inline fs::path fixture_db( const std::string& name )
{
   const fs::path out = temp_dir() / ( name + ".db" );
   if( !fs::exists( out ) ) {
      std::ifstream in( benchlog::test::fixtures_dir() / "db" / ( name + ".sql" ) );
      std::stringstream sql;
      sql << in.rdbuf();
      exec( out, sql.str() );
   }
   return out;
}

// Rows of a query as text cells (NULL = "").
inline std::vector< std::vector< std::string > > query( const fs::path& db, const std::string& sql )
{
   sqlite3* h = nullptr;
   std::vector< std::vector< std::string > > rows;
   EXPECT_EQ( sqlite3_open_v2( db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr ), SQLITE_OK );
   sqlite3_stmt* s = nullptr;
   EXPECT_EQ( sqlite3_prepare_v2( h, sql.c_str(), -1, &s, nullptr ), SQLITE_OK ) << sqlite3_errmsg( h );
   while( s != nullptr && sqlite3_step( s ) == SQLITE_ROW ) {
      std::vector< std::string > row;
      for( int i = 0; i < sqlite3_column_count( s ); ++i ) {
         const auto* t = sqlite3_column_text( s, i );
         row.emplace_back( t ? reinterpret_cast< const char* >( t ) : "" );
      }
      rows.push_back( std::move( row ) );
   }
   sqlite3_finalize( s );
   sqlite3_close( h );
   return rows;
}

// A small benchmark database with the given names (hostile ones in the tests).
inline fs::path named_db( const std::string& file, const std::string& experiment, const std::string& planner, const std::string& extra_sql = {} )
{
   const fs::path out = temp_dir() / file;
   fs::remove( out );
   const auto q = []( const std::string& s ) {
      std::string r = "'";
      for( char c : s ) {
         r += c;
         if( c == '\'' ) {
            r += '\'';
         }
      }
      return r + "'";
   };
   std::string sql =
      "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name VARCHAR(512), totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed INTEGER, setup TEXT, " + std::string( "\"p<b>\"" ) + " INTEGER);"
      "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name VARCHAR(512) NOT NULL, settings TEXT);"
      "CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));"
      "CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, time REAL, solved BOOLEAN, status ENUM, solution_length REAL, simplified_solution_length REAL);"
      "CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL, PRIMARY KEY (runid, time));"
      "INSERT INTO experiments VALUES (1, " + q( experiment ) + ", 1, 10, 1000, 4, 'OMPL 1.5.2', 'host', 'cpu', '2026-01-01', 1, '', 3);"
      "INSERT INTO experiments VALUES (2, " + q( experiment ) + ", 1, 10, 1000, 4, 'OMPL 1.10.0', 'host', 'cpu', '2026-01-02', 1, '', 3);"
      "INSERT INTO plannerConfigs VALUES (1, " + q( planner ) + ", 'range = 0.5' || char(10) || ';');"
      "INSERT INTO plannerConfigs VALUES (2, 'geometric_PRM', '');"
      "INSERT INTO enums VALUES ('status', 6, " + q( "Exact <b>solution</b>" ) + "), ('status', 4, 'Timeout');"
      "INSERT INTO runs VALUES (1, 1, 1, 0.5, 1, 6, 10, 8), (2, 1, 1, 1.5, 1, 6, 12, 9), (3, 1, 2, 2.5, 0, 4, NULL, NULL), (4, 1, 2, 3.5, 1, 6, 11, 11),"
      " (5, 2, 1, 0.25, 1, 6, 9, 7), (6, 2, 1, 0.75, 1, 6, 10, 8), (7, 2, 2, 1.0, 1, 6, 12, 10), (8, 2, 2, 2.0, 1, 7, 13, 12);"
      "INSERT INTO progress VALUES (1, 0.1, 20), (1, 0.2, 15), (1, 0.3, 12), (2, 0.1, 25), (2, 0.2, 14), (5, 0.1, 18), (5, 0.2, 11);" +
      extra_sql;
   exec( out, sql );
   return out;
}

}  // namespace benchlog::serve::test
