// Hostile databases (spec/database.md, "Opening a database"): triggers, tables
// that are views calling functions or never ending, double-quoted strings in the
// schema, a header claiming two billion pages. Every command that opens a database
// and the Python module either refuse the file (exit 1 or 3, a message) or read it
// safely: no trigger fires, no view runs, nothing hangs, a reader never writes.
// The files are made with the raw C API on purpose (the settings benchlog refuses).
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <fstream>

#include "support.hpp"

namespace benchlog::test {

namespace {

const fs::path& fixture_log()
{
   static const fs::path p = fixtures_dir() / "valid" / "ompl-1.6-two-planners.log";
   return p;
}

void raw_exec( const fs::path& db, const std::string& sql )
{
   sqlite3* c = nullptr;
   ASSERT_EQ( sqlite3_open_v2( db.c_str(), &c, SQLITE_OPEN_READWRITE, nullptr ), SQLITE_OK );
   sqlite3_db_config( c, SQLITE_DBCONFIG_DQS_DDL, 1, nullptr );
   sqlite3_db_config( c, SQLITE_DBCONFIG_DQS_DML, 1, nullptr );
   char* message = nullptr;
   const int rc = sqlite3_exec( c, sql.c_str(), nullptr, nullptr, &message );
   EXPECT_EQ( rc, SQLITE_OK ) << ( message != nullptr ? message : "" ) << " in " << sql;
   sqlite3_free( message );
   sqlite3_close( c );
}

std::int64_t count( const fs::path& db, const std::string& table )
{
   return database( db ).scalar( "SELECT count(*) FROM " + table ).value_or( -1 );
}

struct hostile {
   const char* name;
   std::string sql;   // run on a merged database
   bool huge_page_count = false;
};

const std::vector< hostile >& hostiles()
{
   static const std::vector< hostile > all = {
      { "triggers",
        "CREATE TABLE canary(x);"
        "CREATE TRIGGER t1 AFTER INSERT ON runs BEGIN INSERT INTO canary VALUES (1); END;"
        "CREATE TRIGGER t2 AFTER INSERT ON experiments BEGIN INSERT INTO canary VALUES (2); END;"
        "CREATE TRIGGER t3 BEFORE DELETE ON experiments BEGIN SELECT load_extension('/nonexistent'); END;"
        "CREATE TRIGGER t4 AFTER INSERT ON plannerConfigs BEGIN INSERT INTO canary VALUES (3); END;" },
      // A reader that read runs would run the view's function and never end.
      { "view_never_ends",
        "ALTER TABLE runs RENAME TO real_runs;"
        "CREATE VIEW runs AS WITH RECURSIVE c(n) AS (SELECT 1 UNION ALL SELECT n + 1 FROM c) "
        "SELECT r.*, randomblob(1000) AS junk FROM c, real_runs r;" },
      { "view_calls_functions",
        "ALTER TABLE experiments RENAME TO real_experiments;"
        "CREATE VIEW experiments AS SELECT *, load_extension('/nonexistent') AS x, edit('a') AS y FROM real_experiments;" },
      { "double_quoted_strings",
        "ALTER TABLE runs ADD COLUMN note TEXT DEFAULT \"hostile\";"
        "CREATE INDEX dq ON runs(note) WHERE note <> \"x\";"
        "UPDATE experiments SET name = \"name\";" },
      { "huge_page_count", "", true },
   };
   return all;
}

// Patches the header: 2^31 - 1 pages, with the change counter valid so that
// SQLite believes it (https://www.sqlite.org/fileformat.html, offsets 24, 28, 92).
void claim_huge_page_count( const fs::path& db )
{
   std::fstream f( db, std::ios::in | std::ios::out | std::ios::binary );
   char header[ 100 ];
   f.read( header, 100 );
   const unsigned char pages[ 4 ] = { 0x7f, 0xff, 0xff, 0xff };
   std::copy( pages, pages + 4, header + 28 );
   std::copy( header + 24, header + 28, header + 92 );
   f.seekp( 0 );
   f.write( header, 100 );
}

fs::path make( const temp_dir& dir, const hostile& h )
{
   const fs::path db = dir / ( std::string( h.name ) + ".db" );
   EXPECT_EQ( merge( { "-q", "-d", db.string(), fixture_log().string() } ).status, 0 );
   if( !h.sql.empty() ) {
      raw_exec( db, h.sql );
   }
   if( h.huge_page_count ) {
      claim_huge_page_count( db );
   }
   return db;
}

// Exit status of a command under a 60 s limit: 0, 1 or 3, never a hang or a signal.
void expect_refused_or_read( const process_result& r, const std::string& what )
{
   ASSERT_TRUE( r.status == 0 || r.status == 1 || r.status == 3 ) << what << ": status " << r.status << "\n" << r.err;
   if( r.status != 0 ) {
      EXPECT_FALSE( r.err.empty() && r.out.empty() ) << what << ": refused without a message";
   }
}

process_result cli( std::vector< std::string > args )
{
   args.insert( args.begin(), { "/usr/bin/timeout", "-s", "KILL", "60", benchlog_exe().string() } );
   return run( args );
}

}  // namespace

TEST( hostile, readers_refuse_or_read_safely_and_never_write )
{
   for( const auto& h : hostiles() ) {
      SCOPED_TRACE( h.name );
      temp_dir dir;
      const fs::path db = make( dir, h );
      const std::string before = read_file( db );
      const std::string out = ( dir / "out" ).string();
      std::vector< std::pair< std::string, process_result > > results;
      for( const char* to : { "log", "json", "csv" } ) {
         results.emplace_back( std::string( "export --to " ) + to, cli( { "export", db.string(), "--to", to, "-o", out + "-" + to } ) );
      }
      results.emplace_back( "report", cli( { "report", db.string(), "-o", out + ".html" } ) );
      results.emplace_back( "compare", cli( { "compare", db.string(), db.string() } ) );
      results.emplace_back( "info", cli( { "info", db.string() } ) );
      results.emplace_back( "migrate --check", cli( { "migrate", "--check", db.string() } ) );
      for( const auto& [ what, r ] : results ) {
         expect_refused_or_read( r, what );
         EXPECT_EQ( read_file( db ), before ) << what << " changed the file";
      }
      if( std::string( h.name ) == "triggers" ) {
         EXPECT_EQ( count( db, "canary" ), 0 );
      }
      // Views are never run: a table replaced by one is refused by every reader.
      if( std::string( h.name ).rfind( "view", 0 ) == 0 ) {
         for( const auto& [ what, r ] : results ) {
            if( what != "info" && what != "migrate --check" ) {
               EXPECT_NE( r.status, 0 ) << what << " read a view";
            }
         }
      }
   }
}

TEST( hostile, merge_fires_no_trigger )
{
   temp_dir dir;
   const fs::path db = make( dir, hostiles().front() );
   const fs::path log = dir / "other.log";
   std::string text = read_file( fixture_log() );
   text.replace( text.find( "Experiment " ), 11, "Experiment other-" );
   write_file( log, text );
   const process_result r = cli( { "merge", "-q", "-d", db.string(), log.string() } );
   EXPECT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( count( db, "experiments" ), 2 );
   EXPECT_EQ( count( db, "canary" ), 0 );
}

TEST( hostile, python_merge_fires_no_trigger )
{
#ifdef BENCHLOG_PYTHON_DIR
   temp_dir dir;
   const fs::path db = make( dir, hostiles().front() );
   const fs::path log = dir / "other.log";
   std::string text = read_file( fixture_log() );
   text.replace( text.find( "Experiment " ), 11, "Experiment other-" );
   write_file( log, text );
   const fs::path script = dir / "merge.py";
   write_file( script, "import sys, benchlog\nbenchlog.merge(sys.argv[1], [sys.argv[2]])\n" );
   const process_result r = run( { "/usr/bin/env", "PYTHONPATH=" BENCHLOG_PYTHON_DIR, "/usr/bin/timeout", "-s", "KILL", "60", "/usr/bin/python3", script.string(), db.string(), log.string() } );
   EXPECT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( count( db, "experiments" ), 2 );
   EXPECT_EQ( count( db, "canary" ), 0 );
#else
   GTEST_SKIP() << "the Python module is not built";
#endif
}

}  // namespace benchlog::test
