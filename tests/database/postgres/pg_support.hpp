// For the PostgreSQL tests: a throwaway cluster (tests/database/postgres/cluster.sh), the
// benchlog program run as a process, and SQLite databases compared value by value.
#pragma once

#include <gtest/gtest.h>
#include <libpq-fe.h>
#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace benchlog::test::pg {

namespace fs = std::filesystem;

inline std::string read_file( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

using benchlog::test::process_result;
using benchlog::test::temp_dir;
using benchlog::test::wait_for;

inline std::vector< std::string > benchlog_argv( const std::vector< std::string >& args )
{
   std::vector< std::string > argv = { benchlog_exe().string() };
   argv.insert( argv.end(), args.begin(), args.end() );
   return argv;
}

// benchlog ARGS... with `env` added, started with its output in files; returns the pid.
inline pid_t spawn( const std::vector< std::string >& args, const fs::path& out, const fs::path& err, const std::vector< std::string >& env = {} )
{
   process_options o;
   o.env = env;
   return benchlog::test::spawn( benchlog_argv( args ), out, err, o );
}

// benchlog ARGS... with `env` added, to its end.
inline process_result run( const std::vector< std::string >& args, const std::vector< std::string >& env = {} )
{
   process_options o;
   o.env = env;
   return benchlog::test::run( benchlog_argv( args ), o );
}

// The cluster: the one of the ctest fixture (BENCHLOG_TEST_PG_STATE names its state
// file), or one this process starts and stops. Empty socket() when none can run.
class cluster {
public:
   // A cluster of its own, for a test that restarts it.
   static std::unique_ptr< cluster > start_private( std::string& why )
   {
      auto c = std::unique_ptr< cluster >( new cluster );
      c->m_state = ( fs::temp_directory_path() / ( "benchlog-pgstate-" + std::to_string( ::getpid() ) + "-" + std::to_string( ++private_count() ) ) ).string();
      c->m_owned = true;
      if( !c->start( why ) ) {
         return nullptr;
      }
      return c;
   }

   static cluster& shared()
   {
      static cluster c = [] {
         cluster k;
         const char* state = std::getenv( "BENCHLOG_TEST_PG_STATE" );
         if( state != nullptr && fs::exists( state ) ) {
            k.m_state = state;
            k.load();
         }
         else {
            k.m_state = ( fs::temp_directory_path() / ( "benchlog-pgstate-" + std::to_string( ::getpid() ) ) ).string();
            k.m_owned = true;
            k.start( k.m_why );
         }
         return k;
      }();
      // A cluster of this program's own stops with the last test, before tmp_guard.cpp
      // looks into $TMPDIR (where its state file is); a static's destructor runs later.
      static const bool stopped_at_the_end = c.m_owned && ::testing::AddGlobalTestEnvironment( new stop_at_the_end( c ) ) != nullptr;
      static_cast< void >( stopped_at_the_end );
      return c;
   }

   ~cluster() { stop(); }

   // Stops a cluster this program started and removes its state file.
   void stop()
   {
      if( m_owned && !m_state.empty() ) {
         if( !m_socket.empty() ) {
            script( "stop" );
         }
         std::error_code ec;
         fs::remove( m_state, ec );
         m_socket.clear();
         m_owned = false;
      }
   }

   // What cluster.sh said on its last call.
   const std::string& errors() const { return m_errors; }
   cluster( cluster&& o ) noexcept : m_state( std::move( o.m_state ) ), m_socket( std::move( o.m_socket ) ), m_user( std::move( o.m_user ) ), m_why( std::move( o.m_why ) ), m_errors( std::move( o.m_errors ) ), m_owned( o.m_owned ) { o.m_owned = false; }

   bool available() const { return !m_socket.empty(); }
   const std::string& why() const { return m_why; }

   // A fresh database of this name; its URI.
   std::string create_database( const std::string& name )
   {
      admin( "DROP DATABASE IF EXISTS \"" + name + "\"" );
      admin( "CREATE DATABASE \"" + name + "\"" );
      return uri( name );
   }
   std::string uri( const std::string& name ) const { return "postgresql:///" + name + "?host=" + m_socket + "&port=5432&user=" + m_user; }
   const std::string& socket() const { return m_socket; }
   const std::string& user() const { return m_user; }

   bool restart() { return script( "restart" ) == 0; }

   void admin( const std::string& sql ) const
   {
      PGconn* c = PQconnectdb( uri( "postgres" ).c_str() );
      ASSERT_EQ( PQstatus( c ), CONNECTION_OK ) << PQerrorMessage( c );
      PQsetNoticeProcessor( c, []( void*, const char* ) {}, nullptr );
      PGresult* r = PQexec( c, sql.c_str() );
      EXPECT_EQ( PQresultStatus( r ), PGRES_COMMAND_OK ) << PQerrorMessage( c );
      PQclear( r );
      PQfinish( c );
   }

private:
   struct stop_at_the_end : ::testing::Environment {
      explicit stop_at_the_end( cluster& c ) : m_cluster( c ) {}
      void TearDown() override { m_cluster.stop(); }
      cluster& m_cluster;
   };

   cluster() = default;
   static int& private_count()
   {
      static int n = 0;
      return n;
   }
   int script( const std::string& command ) const
   {
      const auto r = benchlog::test::run( { "/bin/sh", ( source_dir() / "tests" / "database" / "postgres" / "cluster.sh" ).string(), command, m_state } );
      m_errors = r.err;
      return r.status;
   }
   bool start( std::string& why )
   {
      const int code = script( "start" );
      if( code != 0 ) {
         why = code == 77 ? "no PostgreSQL server here: " + m_errors : "cannot start a PostgreSQL cluster: " + m_errors;
         return false;
      }
      load();
      return available();
   }
   void load()
   {
      std::ifstream in( m_state );
      std::getline( in, m_socket );
      std::getline( in, m_user );
   }

   std::string m_state;
   std::string m_socket;
   std::string m_user;
   std::string m_why;
   mutable std::string m_errors;
   bool m_owned = false;
};

#define BENCHLOG_NEED_POSTGRES()                                             \
   do {                                                                      \
      if( !::benchlog::test::pg::cluster::shared().available() ) {          \
         GTEST_SKIP() << ::benchlog::test::pg::cluster::shared().why();     \
      }                                                                      \
   } while( false )

// ---------------------------------------------------------------------------
// SQLite databases compared.

class sqlite_file {
public:
   explicit sqlite_file( const fs::path& p )
   {
      if( sqlite3_open_v2( p.c_str(), &m_db, SQLITE_OPEN_READONLY, nullptr ) != SQLITE_OK ) {
         ADD_FAILURE() << "cannot open " << p;
      }
   }
   ~sqlite_file() { sqlite3_close( m_db ); }
   sqlite_file( const sqlite_file& ) = delete;
   sqlite_file& operator=( const sqlite_file& ) = delete;

   // Every row as text, each value with its storage class ("real:0.5").
   std::vector< std::vector< std::string > > rows( const std::string& sql ) const
   {
      std::vector< std::vector< std::string > > out;
      sqlite3_stmt* s = nullptr;
      if( sqlite3_prepare_v2( m_db, sql.c_str(), -1, &s, nullptr ) != SQLITE_OK ) {
         ADD_FAILURE() << sqlite3_errmsg( m_db ) << " in " << sql;
         return out;
      }
      while( sqlite3_step( s ) == SQLITE_ROW ) {
         std::vector< std::string > row;
         for( int i = 0; i < sqlite3_column_count( s ); ++i ) {
            switch( sqlite3_column_type( s, i ) ) {
               case SQLITE_NULL:
                  row.emplace_back( "null" );
                  break;
               case SQLITE_INTEGER:
                  row.push_back( "integer:" + std::to_string( sqlite3_column_int64( s, i ) ) );
                  break;
               case SQLITE_FLOAT: {
                  char buffer[ 40 ];
                  std::snprintf( buffer, sizeof( buffer ), "real:%.17g", sqlite3_column_double( s, i ) );
                  row.emplace_back( buffer );
                  break;
               }
               default:
                  row.push_back( "text:" + std::string( reinterpret_cast< const char* >( sqlite3_column_text( s, i ) ), std::size_t( sqlite3_column_bytes( s, i ) ) ) );
            }
         }
         out.push_back( std::move( row ) );
      }
      sqlite3_finalize( s );
      return out;
   }

   std::vector< std::string > column_names( const std::string& table ) const
   {
      std::vector< std::string > out;
      for( const auto& r : rows( "SELECT name FROM pragma_table_info('" + table + "')" ) ) {
         out.push_back( r[ 0 ].substr( 5 ) );
      }
      return out;
   }

private:
   sqlite3* m_db = nullptr;
};

inline std::string quoted( const std::string& name )
{
   std::string out = "\"";
   for( char c : name ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   return out + "\"";
}

// Table by table, column by column (name, declared type, order), value by value
// (with its storage class), in rowid order; the views' SQL; sqlite_sequence.
inline void expect_same_database( const fs::path& expected, const fs::path& actual )
{
   sqlite_file a( expected );
   sqlite_file b( actual );
   for( const std::string table : { "experiments", "plannerConfigs", "enums", "runs", "progress", "benchlog_logs", "sqlite_sequence" } ) {
      const auto info = "SELECT cid, name, type, \"notnull\", dflt_value, pk FROM pragma_table_info('" + table + "')";
      ASSERT_EQ( a.rows( info ), b.rows( info ) ) << "columns of " << table;
      std::string select;
      for( const auto& c : a.column_names( table ) ) {
         if( table == "benchlog_logs" && c == "merged_at" ) {
            continue;   // the time of the merge
         }
         select += ( select.empty() ? "" : ", " ) + quoted( c );
      }
      const auto sql = "SELECT " + select + " FROM " + quoted( table ) + " ORDER BY rowid";
      const auto ra = a.rows( sql );
      const auto rb = b.rows( sql );
      ASSERT_EQ( ra.size(), rb.size() ) << "rows of " << table;
      for( std::size_t i = 0; i < ra.size(); ++i ) {
         ASSERT_EQ( ra[ i ], rb[ i ] ) << "row " << i + 1 << " of " << table;
      }
   }
   const std::string views = "SELECT name, sql FROM sqlite_master WHERE type = 'view' ORDER BY name";
   EXPECT_EQ( a.rows( views ), b.rows( views ) );
}

// The database as a multiset of runs, each with its experiment, its planner
// configuration and its progress samples, all by column name (ids and column order
// left out): what concurrent merges must agree on.
inline std::vector< std::string > runs_as_set( const fs::path& file )
{
   sqlite_file db( file );
   const auto by_name = [ & ]( const std::string& table, const std::vector< std::string >& skip ) {
      std::map< std::string, std::vector< std::string > > out;   // id -> "column=value" sorted
      const auto names = db.column_names( table );
      std::string select;
      for( const auto& n : names ) {
         select += ( select.empty() ? "" : ", " ) + quoted( n );
      }
      for( const auto& r : db.rows( "SELECT " + select + " FROM " + quoted( table ) ) ) {
         std::vector< std::string > fields;
         std::string key;
         for( std::size_t i = 0; i < names.size(); ++i ) {
            if( names[ i ] == "id" || names[ i ] == "runid" ) {
               key = r[ i ];
            }
            if( std::find( skip.begin(), skip.end(), names[ i ] ) == skip.end() && r[ i ] != "null" ) {
               fields.push_back( names[ i ] + "=" + r[ i ] );
            }
         }
         std::sort( fields.begin(), fields.end() );
         auto& slot = out[ key ];
         std::string joined;
         for( const auto& f : fields ) {
            joined += f + "|";
         }
         slot.push_back( joined );
      }
      return out;
   };
   const auto experiments = by_name( "experiments", { "id" } );
   const auto planners = by_name( "plannerConfigs", { "id" } );
   const auto progress = by_name( "progress", { "runid" } );
   std::vector< std::string > out;
   const auto names = db.column_names( "runs" );
   std::string select;
   for( const auto& n : names ) {
      select += ( select.empty() ? "" : ", " ) + quoted( n );
   }
   for( const auto& r : db.rows( "SELECT " + select + " FROM runs" ) ) {
      std::string s;
      std::vector< std::string > fields;
      for( std::size_t i = 0; i < names.size(); ++i ) {
         if( names[ i ] == "experimentid" ) {
            s += "E{" + experiments.at( r[ i ] ).front() + "}";
         }
         else if( names[ i ] == "plannerid" ) {
            s += "P{" + planners.at( r[ i ] ).front() + "}";
         }
         else if( names[ i ] != "id" && r[ i ] != "null" ) {
            fields.push_back( names[ i ] + "=" + r[ i ] );
         }
      }
      std::sort( fields.begin(), fields.end() );
      for( const auto& f : fields ) {
         s += f + "|";
      }
      const auto id = std::find( names.begin(), names.end(), "id" ) - names.begin();
      if( const auto p = progress.find( r[ std::size_t( id ) ] ); p != progress.end() ) {
         auto samples = p->second;
         std::sort( samples.begin(), samples.end() );
         for( const auto& x : samples ) {
            s += "S{" + x + "}";
         }
      }
      out.push_back( std::move( s ) );
   }
   std::sort( out.begin(), out.end() );
   return out;
}

// fixtures/valid/*.log and the shared dialect samples (edge_dupcol left out: its
// repeated column is stored by the reader's first-wins rule, checked elsewhere).
inline std::vector< std::string > fixture_logs()
{
   std::vector< std::string > out;
   for( const auto& p : files_in( fixtures_dir() / "valid", ".log" ) ) {
      out.push_back( p.string() );
   }
   for( const auto& p : files_in( shared_dir() / "corpus" / "dialects", ".log" ) ) {
      if( p.stem() != "edge_dupcol" ) {
         out.push_back( p.string() );
      }
   }
   return out;
}

// A valid OMPL log of one planner with `runs` runs, for the tests that need a log
// that takes a while.
inline void write_big_log( const fs::path& path, const std::string& experiment, std::size_t runs )
{
   std::ofstream o( path );
   o << "OMPL version 1.6.0\nExperiment " << experiment << "\n0 experiment properties\nRunning on host\nStarting at 2024-01-01 00:00:00\n"
     << "<<<|\nsetup\n|>>>\n<<<|\ncpu\n|>>>\n1 is the random seed\n5 seconds per run\n4096 MB per run\n"
     << runs << " runs per planner\n1.0 seconds spent to collect the data\n0 enum types\n1 planners\ngeometric_RRT\n1 common properties\nrange = 0\n"
     << "4 properties for each run\nsolved BOOLEAN\ntime REAL\nlength REAL\nstates INTEGER\n"
     << runs << " runs\n";
   for( std::size_t i = 0; i < runs; ++i ) {
      o << ( i % 3 != 0 ? "1" : "0" ) << "; 0." << ( i % 997 + 1 ) << "; " << i << ".25; " << i * 7 << "; \n";
   }
   o << ".\n";
}

// As write_big_log(), with `samples` progress samples per run (best cost, time).
inline void write_progress_log( const fs::path& path, const std::string& experiment, std::size_t runs, std::size_t samples )
{
   std::ofstream o( path );
   o << "OMPL version 1.6.0\nExperiment " << experiment << "\n0 experiment properties\nRunning on host\nStarting at 2024-01-01 00:00:00\n"
     << "<<<|\nsetup\n|>>>\n<<<|\ncpu\n|>>>\n1 is the random seed\n5 seconds per run\n4096 MB per run\n"
     << runs << " runs per planner\n1.0 seconds spent to collect the data\n0 enum types\n1 planners\ngeometric_RRTstar\n1 common properties\nrange = 0\n"
     << "4 properties for each run\nbest cost REAL\niterations INTEGER\nsolved BOOLEAN\ntime REAL\n"
     << runs << " runs\n";
   for( std::size_t i = 0; i < runs; ++i ) {
      o << 1.5 + double( i % 101 ) / 7 << "; " << i * 3 << "; " << ( i % 5 != 0 ? 1 : 0 ) << "; 0." << ( i * 37 ) % 100000 + 1 << "; \n";
   }
   o << "2 progress properties for each run\nbest cost REAL\ntime REAL\n" << runs << " runs\n";
   for( std::size_t i = 0; i < runs; ++i ) {
      for( std::size_t s = 0; s < samples; ++s ) {
         o << 2.0 - double( s ) / 10 << ',' << 0.05 * double( s + 1 ) << ",;";
      }
      o << '\n';
   }
   o << ".\n";
}

inline std::int64_t scalar( const std::string& uri, const std::string& sql )
{
   PGconn* c = PQconnectdb( uri.c_str() );
   std::int64_t v = -1;
   if( PQstatus( c ) == CONNECTION_OK ) {
      PGresult* r = PQexec( c, sql.c_str() );
      if( PQresultStatus( r ) == PGRES_TUPLES_OK && PQntuples( r ) == 1 ) {
         v = std::atoll( PQgetvalue( r, 0, 0 ) );
      }
      else {
         ADD_FAILURE() << PQerrorMessage( c ) << " in " << sql;
      }
      PQclear( r );
   }
   else {
      ADD_FAILURE() << PQerrorMessage( c );
   }
   PQfinish( c );
   return v;
}

// The first column of every row, as text.
inline std::vector< std::string > column( const std::string& uri, const std::string& sql )
{
   std::vector< std::string > out;
   PGconn* c = PQconnectdb( uri.c_str() );
   if( PQstatus( c ) == CONNECTION_OK ) {
      PGresult* r = PQexec( c, sql.c_str() );
      if( PQresultStatus( r ) == PGRES_TUPLES_OK ) {
         for( int i = 0; i < PQntuples( r ); ++i ) {
            out.emplace_back( PQgetvalue( r, i, 0 ) );
         }
      }
      else {
         ADD_FAILURE() << PQerrorMessage( c ) << " in " << sql;
      }
      PQclear( r );
   }
   else {
      ADD_FAILURE() << PQerrorMessage( c );
   }
   PQfinish( c );
   return out;
}

}  // namespace benchlog::test::pg
