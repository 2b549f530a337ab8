// Nothing lost or half-written (spec/database.md, "Merging"): a broken log adds
// nothing, re-merging adds nothing, concurrent writers both succeed, --replace
// keeps the old database unless every log merged, a killed merge leaves the
// database as it was; and the command line's exit codes.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <csignal>
#include <thread>

#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "support.hpp"

namespace benchlog::test {

namespace {

fs::path fixture( const char* name )
{
   return fixtures_dir() / "valid" / name;
}

// The log cut in the middle of a planner's run rows.
fs::path truncated_log( const temp_dir& dir )
{
   const std::string text = read_file( fixture( "ompl-1.6-two-planners.log" ) );
   const std::size_t cut = text.find( "31; 10.3398" );
   write_file( dir / "truncated.log", text.substr( 0, cut + 5 ) );
   return dir / "truncated.log";
}

// A log with `runs` + 1 runs, for tests that need a merge that lasts.
fs::path long_log( const temp_dir& dir, const std::string& name, std::size_t runs, const std::string& experiment )
{
   std::string text = "OMPL version 1.6.0\nExperiment " + experiment + "\nRunning on lab-pc\nStarting at 2023-11-05 03:54:37\n<<<|\nsetup\n|>>>\n"
                      "1 is the random seed\n5 seconds per run\n4096 MB per run\n7.5 seconds spent to collect the data\n"
                      "1 enum type\nstatus|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|Exact solution|Crash|Unknown status\n"
                      "2 planners\ngeometric_RRTConnect\n1 common properties\nrange = 0\n6 properties for each run\n"
                      "graph states INTEGER\nmemory REAL\nsolution length REAL\nsolved BOOLEAN\nstatus ENUM\ntime REAL\n" +
                      std::to_string( runs ) + " runs\n";
   for( std::size_t i = 0; i < runs; ++i ) {
      text += std::to_string( 30 + i % 7 ) + "; 10.3398; 1.94679; 1; 6; 0.000281312; \n";
   }
   text += ".\ngeometric_RRTstar\n0 common properties\n1 properties for each run\ntime REAL\n1 runs\n0.5; \n.\n";
   write_file( dir / name, text );
   return dir / name;
}

std::int64_t runs_of( const fs::path& log )
{
   temp_dir scratch;
   merge( { "-q", "-d", ( scratch / "count.db" ).string(), log.string() } );
   return database( scratch / "count.db" ).scalar( "SELECT count(*) FROM runs" ).value_or( -1 );
}

TEST( safety, a_truncated_log_leaves_the_database_unchanged )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   ASSERT_EQ( merge( { "-q", "-d", db.string(), fixture( "ompl-2.0.log" ).string() } ).status, 0 );
   const std::string before = read_file( db );
   const fs::path broken = truncated_log( dir );
   const process_result r = merge( { "-d", db.string(), broken.string() } );
   EXPECT_EQ( r.status, 1 );
   EXPECT_EQ( read_file( db ), before ) << "the database changed";
   // The report names the log and its first diagnostic, in the FILE:LINE:COL form.
   EXPECT_NE( r.err.find( broken.string() + ":" ), std::string::npos ) << r.err;
   EXPECT_NE( r.err.find( ": error: " ), std::string::npos ) << r.err;
   EXPECT_NE( r.err.find( "log rejected, nothing of it was added" ), std::string::npos ) << r.err;
   EXPECT_NE( r.out.find( "0 logs merged" ), std::string::npos ) << r.out;
   EXPECT_NE( r.out.find( "1 rejected" ), std::string::npos ) << r.out;
}

TEST( safety, the_other_logs_still_merge )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   const process_result r = merge( { "-d", db.string(), fixture( "ompl-2.0.log" ).string(), truncated_log( dir ).string(), fixture( "ompl-1.0.log" ).string() } );
   EXPECT_EQ( r.status, 1 ) << r.err;
   const database d( db );
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM experiments" ), 2 );
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM benchlog_logs" ), 2 );
   // Ids stay dense: the rejected log's transaction took none.
   EXPECT_EQ( d.scalar( "SELECT max(id) FROM experiments" ), 2 );
   EXPECT_EQ( d.query( "PRAGMA integrity_check" )[ 0 ][ 0 ].text, "ok" );
}

TEST( safety, an_invalid_log_adds_nothing )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   ASSERT_EQ( merge( { "-q", "-d", db.string(), fixture( "ompl-2.0.log" ).string() } ).status, 0 );
   const std::string before = read_file( db );
   // Valid syntax, but a row with a value too few (E207): found after rows were written.
   std::string text = read_file( fixture( "ompl-1.6-two-planners.log" ) );
   text.replace( text.find( "1.924745; 2906; 1; 0.115305; " ), 29, "1.924745; 2906; 0.115305; " );
   write_file( dir / "invalid.log", text );
   const process_result r = merge( { "-d", db.string(), ( dir / "invalid.log" ).string() } );
   EXPECT_EQ( r.status, 1 );
   EXPECT_NE( r.err.find( ": error: " ), std::string::npos ) << r.err;
   EXPECT_NE( r.err.find( "[E" ), std::string::npos ) << r.err;
   EXPECT_EQ( read_file( db ), before );
}

TEST( safety, merging_a_log_again_adds_nothing_and_says_so )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   const fs::path log = fixture( "ompl-1.6-two-planners.log" );
   ASSERT_EQ( merge( { "-q", "-d", db.string(), log.string() } ).status, 0 );
   const std::string before = read_file( db );
   const process_result again = merge( { "-d", db.string(), log.string() } );
   EXPECT_EQ( again.status, 0 );
   EXPECT_NE( again.err.find( "already in the database" ), std::string::npos ) << again.err;
   EXPECT_NE( again.out.find( "0 logs merged (0 runs), 1 skipped" ), std::string::npos ) << again.out;
   EXPECT_EQ( read_file( db ), before );

   // A copy under another name is the same content.
   fs::copy_file( log, dir / "copy.log" );
   const process_result copy = merge( { "-q", "-d", db.string(), ( dir / "copy.log" ).string(), log.string() } );
   EXPECT_EQ( copy.status, 0 );
   EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM experiments" ), 1 );

   // The recorded hash is the file's SHA-256.
   EXPECT_EQ( database( db ).query( "SELECT hash FROM benchlog_logs" )[ 0 ][ 0 ].text, storage::sha256_hex( read_file( log ) ) );

   const process_result forced = merge( { "-q", "--allow-duplicates", "-d", db.string(), log.string() } );
   EXPECT_EQ( forced.status, 0 );
   EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM experiments" ), 2 );
   // Planner configurations are shared by (name, settings).
   EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM plannerConfigs" ), 2 );
}

TEST( safety, the_same_log_twice_in_one_call_is_merged_once )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   const fs::path log = fixture( "ompl-2.0.log" );
   const process_result r = merge( { "-d", db.string(), log.string(), log.string() } );
   EXPECT_EQ( r.status, 0 );
   EXPECT_NE( r.out.find( "1 log merged" ), std::string::npos ) << r.out;
   EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM experiments" ), 1 );
}

TEST( safety, two_writers_at_once_both_succeed )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   std::vector< std::string > first = { benchlog_exe().string(), "merge", "-q", "-d", db.string() };
   std::vector< std::string > second = first;
   for( int i = 0; i < 4; ++i ) {
      first.push_back( long_log( dir, "a" + std::to_string( i ) + ".log", 20000, "a" + std::to_string( i ) ).string() );
      second.push_back( long_log( dir, "b" + std::to_string( i ) + ".log", 20000, "b" + std::to_string( i ) ).string() );
   }
   // Both also merge the same log: it must end up in the database once.
   first.push_back( fixture( "ompl-2.0.log" ).string() );
   second.push_back( fixture( "ompl-2.0.log" ).string() );
   const pid_t a = spawn( first, dir / "a.out", dir / "a.err" );
   const pid_t b = spawn( second, dir / "b.out", dir / "b.err" );
   EXPECT_EQ( wait_for( a ), 0 ) << read_file( dir / "a.err" );
   EXPECT_EQ( wait_for( b ), 0 ) << read_file( dir / "b.err" );
   const database d( db );
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM experiments" ), 9 );
   EXPECT_EQ( d.scalar( "SELECT count(DISTINCT hash) FROM benchlog_logs" ), 9 );
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM runs" ), 8 * 20001 + runs_of( fixture( "ompl-2.0.log" ) ) );
   EXPECT_EQ( d.query( "PRAGMA integrity_check" )[ 0 ][ 0 ].text, "ok" );
   // Each log's runs are contiguous: a log is written whole, in order, by one writer at a time.
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM (SELECT experimentid FROM runs GROUP BY experimentid HAVING max(id) - min(id) + 1 != count(*))" ), 0 );
}

TEST( safety, replace_keeps_the_old_database_when_a_log_fails )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   ASSERT_EQ( merge( { "-q", "-d", db.string(), fixture( "ompl-2.0.log" ).string() } ).status, 0 );
   const std::string before = read_file( db );
   const process_result r = merge( { "-q", "--replace", "-d", db.string(), fixture( "ompl-1.0.log" ).string(), truncated_log( dir ).string() } );
   EXPECT_EQ( r.status, 1 );
   EXPECT_NE( r.err.find( "left as it was" ), std::string::npos ) << r.err;
   EXPECT_EQ( read_file( db ), before );
   // No temporary database left behind.
   for( const auto& e : fs::directory_iterator( dir.path() ) ) {
      EXPECT_EQ( e.path().filename().string().find( ".benchlog-" ), std::string::npos ) << e.path();
   }

   const process_result ok = merge( { "-q", "--replace", "-d", db.string(), fixture( "ompl-1.0.log" ).string() } );
   EXPECT_EQ( ok.status, 0 ) << ok.err;
   const database d( db );
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM experiments" ), 1 );
   EXPECT_EQ( d.query( "SELECT version FROM experiments" )[ 0 ][ 0 ].text, "OMPL 1.0.0" );
}

TEST( safety, a_killed_merge_leaves_the_database_as_it_was )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   ASSERT_EQ( merge( { "-q", "-d", db.string(), fixture( "ompl-2.0.log" ).string() } ).status, 0 );
   const auto snapshot = []( const fs::path& p ) {
      const database d( p );
      std::vector< std::vector< std::vector< cell > > > all;
      for( const auto& t : reference_tables() ) {
         all.push_back( d.read( t ).rows );
      }
      return all;
   };
   const auto before = snapshot( db );
   const fs::path big = long_log( dir, "big.log", 400000, "big" );
   const pid_t pid = spawn( { benchlog_exe().string(), "merge", "-q", "-d", db.string(), big.string() }, dir / "k.out", dir / "k.err" );
   ASSERT_GT( pid, 0 ) << "cannot start benchlog";   // never kill( -1 )
   // Kill it while its transaction is open (the rollback journal exists).
   const fs::path journal = db.string() + "-journal";
   bool in_transaction = false;
   for( int i = 0; i < 3000 && !in_transaction; ++i ) {
      std::this_thread::sleep_for( std::chrono::milliseconds( 5 ) );
      in_transaction = fs::exists( journal ) && fs::file_size( journal ) > 0;
   }
   ::kill( pid, SIGKILL );
   wait_for( pid );
   EXPECT_TRUE( in_transaction ) << "the merge ended before it could be killed";
   // The next connection rolls the hot journal back.
   {
      sqlite::connection c( db.string() );
   }
   EXPECT_EQ( database( db ).query( "PRAGMA integrity_check" )[ 0 ][ 0 ].text, "ok" );
   EXPECT_TRUE( snapshot( db ) == before );
   EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM benchlog_logs" ), 1 );
}

// Batches (spec/database.md, "Merging"): logs share a transaction, each in a
// savepoint of its own.

// The reference tables and the hashes of benchlog_logs: what two databases must
// share when they hold the same logs (merged_at differs).
std::vector< std::vector< std::vector< cell > > > contents( const fs::path& p )
{
   const database d( p );
   std::vector< std::vector< std::vector< cell > > > all;
   for( const auto& t : reference_tables() ) {
      const table x = d.read( t );
      std::vector< std::vector< cell > > names;
      for( const auto& c : x.columns ) {
         cell n;
         n.type = SQLITE_TEXT;
         n.text = c.name + " " + c.type;
         names.push_back( { n } );
      }
      all.push_back( names );
      all.push_back( x.rows );
   }
   all.push_back( d.query( "SELECT hash, file, experimentid FROM benchlog_logs ORDER BY experimentid" ) );
   all.push_back( d.query( "SELECT name, seq FROM sqlite_sequence ORDER BY name" ) );
   all.push_back( d.query( "SELECT name, sql FROM sqlite_master WHERE type = 'view' ORDER BY name" ) );
   return all;
}

// `count` logs of `runs` runs each, named log-00.log ...; every third adds a run
// column of its own, so that batches change the schema.
std::vector< std::string > many_logs( const temp_dir& dir, std::size_t count, std::size_t runs )
{
   std::vector< std::string > files;
   for( std::size_t i = 0; i < count; ++i ) {
      const std::string name = ( i < 10 ? "log-0" : "log-" ) + std::to_string( i ) + ".log";
      const fs::path log = long_log( dir, name, runs, "many" + std::to_string( i ) );
      if( i % 3 == 2 ) {
         std::string text = read_file( log );
         text.replace( text.find( "memory REAL" ), 11, "memory_" + std::to_string( i ) + " REAL" );
         write_file( log, text );
      }
      files.push_back( log.string() );
   }
   return files;
}

// A rejected log in the middle of a batch (here one that added a run column and a
// planner before it broke off) leaves exactly the database the other logs make
// alone: its rows, column, planner and ids are all rolled back to its savepoint.
TEST( safety, a_rejected_log_in_a_batch_leaves_exactly_the_others )
{
   temp_dir dir;
   std::vector< std::string > logs = many_logs( dir, 6, 50 );
   std::string bad = read_file( long_log( dir, "bad.log", 2000, "bad" ) );
   bad.replace( bad.find( "memory REAL" ), 11, "only_the_bad_log REAL" );
   bad.replace( bad.find( "geometric_RRTConnect" ), 20, "geometric_BadPlanner" );
   write_file( dir / "bad.log", bad.substr( 0, bad.size() / 2 ) );
   for( std::size_t k : { std::size_t( 0 ), std::size_t( 3 ), std::size_t( 6 ) } ) {
      std::vector< std::string > with_bad = logs;
      with_bad.insert( with_bad.begin() + std::ptrdiff_t( k ), ( dir / "bad.log" ).string() );
      const fs::path db = dir / ( "with-bad-" + std::to_string( k ) + ".db" );
      std::vector< std::string > args = { "-q", "-d", db.string() };
      args.insert( args.end(), with_bad.begin(), with_bad.end() );
      const process_result r = merge( args );
      EXPECT_EQ( r.status, 1 ) << r.err;
      EXPECT_NE( r.err.find( "bad.log: error: log rejected" ), std::string::npos ) << r.err;
      const fs::path alone = dir / ( "alone-" + std::to_string( k ) + ".db" );
      args = { "-q", "-d", alone.string() };
      args.insert( args.end(), logs.begin(), logs.end() );
      ASSERT_EQ( merge( args ).status, 0 );
      EXPECT_TRUE( contents( db ) == contents( alone ) ) << "the bad log at position " << k << " left a trace";
      EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM pragma_table_info('runs') WHERE name = 'only_the_bad_log'" ), 0 );
      EXPECT_EQ( database( db ).query( "PRAGMA integrity_check" )[ 0 ][ 0 ].text, "ok" );
   }
}

// The same content twice in one batch, under its name and a copy's: merged once.
TEST( safety, a_copy_in_the_same_batch_is_merged_once )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   const fs::path log = fixture( "ompl-2.0.log" );
   fs::copy_file( log, dir / "copy.log" );
   const process_result r = merge( { "-d", db.string(), fixture( "ompl-1.0.log" ).string(), log.string(), ( dir / "copy.log" ).string(), log.string() } );
   EXPECT_EQ( r.status, 0 ) << r.err;
   EXPECT_NE( r.out.find( "2 logs merged" ), std::string::npos ) << r.out;
   EXPECT_NE( r.out.find( "2 skipped" ), std::string::npos ) << r.out;
   const database d( db );
   EXPECT_EQ( d.scalar( "SELECT count(*) FROM experiments" ), 2 );
   EXPECT_EQ( d.scalar( "SELECT max(id) FROM experiments" ), 2 );
}

// Batches of 1, 4 and 256 logs give the same database.
TEST( safety, batch_sizes_give_the_same_database )
{
   temp_dir dir;
   const std::vector< std::string > logs = many_logs( dir, 9, 40 );
   std::vector< std::vector< std::vector< std::vector< cell > > > > results;
   for( const char* every : { "1", "4", "256" } ) {
      const fs::path db = dir / ( std::string( "every-" ) + every + ".db" );
      std::vector< std::string > args = { "-q", "--commit-every", every, "-d", db.string() };
      args.insert( args.end(), logs.begin(), logs.end() );
      ASSERT_EQ( merge( args ).status, 0 );
      results.push_back( contents( db ) );
   }
   EXPECT_TRUE( results[ 0 ] == results[ 1 ] );
   EXPECT_TRUE( results[ 0 ] == results[ 2 ] );
}

// SIGKILL in the middle of a batch loses at most the logs since the last commit
// (whole batches are in the database, nothing of the others); running the same
// merge again completes the database to exactly what one uninterrupted merge makes.
TEST( safety, a_killed_batch_is_completed_by_a_rerun )
{
   temp_dir dir;
   const std::vector< std::string > logs = many_logs( dir, 40, 3000 );
   constexpr int every = 4;
   const fs::path db = dir / "killed.db";
   std::vector< std::string > command = { benchlog_exe().string(), "merge", "-q", "--commit-every", std::to_string( every ), "-d", db.string() };
   command.insert( command.end(), logs.begin(), logs.end() );
   const pid_t pid = spawn( command, dir / "k.out", dir / "k.err" );
   ASSERT_GT( pid, 0 ) << "cannot start benchlog";   // never kill( -1 )
   // Kill it once a batch has committed and the next one is open.
   std::int64_t committed = 0;
   bool in_batch = false;
   for( int i = 0; i < 6000 && !( committed > 0 && in_batch ); ++i ) {
      std::this_thread::sleep_for( std::chrono::milliseconds( 2 ) );
      if( fs::exists( db ) ) {
         sqlite3* c = nullptr;
         if( sqlite3_open_v2( db.c_str(), &c, SQLITE_OPEN_READONLY, nullptr ) == SQLITE_OK ) {
            sqlite3_stmt* s = nullptr;
            if( sqlite3_prepare_v2( c, "SELECT count(*) FROM benchlog_logs", -1, &s, nullptr ) == SQLITE_OK && sqlite3_step( s ) == SQLITE_ROW ) {
               committed = sqlite3_column_int64( s, 0 );
            }
            sqlite3_finalize( s );
         }
         sqlite3_close( c );
      }
      const fs::path journal = db.string() + "-journal";
      std::error_code ec;
      in_batch = committed > 0 && fs::exists( journal, ec ) && fs::file_size( journal, ec ) > 0;
   }
   ::kill( pid, SIGKILL );
   wait_for( pid );
   ASSERT_TRUE( committed > 0 && in_batch ) << "the merge ended before it could be killed";
   {
      sqlite::connection c( db.string() );   // rolls the hot journal back
   }
   const database killed( db );
   EXPECT_EQ( killed.query( "PRAGMA integrity_check" )[ 0 ][ 0 ].text, "ok" );
   const std::int64_t kept = killed.scalar( "SELECT count(*) FROM benchlog_logs" ).value_or( -1 );
   EXPECT_GT( kept, 0 );
   EXPECT_LT( kept, std::int64_t( logs.size() ) );
   EXPECT_EQ( killed.scalar( "SELECT count(*) FROM experiments" ), kept );
   EXPECT_EQ( killed.scalar( "SELECT count(*) FROM runs" ), kept * 3001 );

   const process_result again = merge( std::vector< std::string >( command.begin() + 2, command.end() ) );
   EXPECT_EQ( again.status, 0 ) << again.err;
   const fs::path whole = dir / "whole.db";
   std::vector< std::string > once = { "-q", "-d", whole.string() };
   once.insert( once.end(), logs.begin(), logs.end() );
   ASSERT_EQ( merge( once ).status, 0 );
   EXPECT_TRUE( contents( db ) == contents( whole ) ) << "the re-run did not complete the database";
}

// Interrupted (SIGINT, SIGTERM, SIGHUP) while --replace builds the new database:
// the old one stays as it was and the temporary database and its journal go.
TEST( safety, an_interrupted_replace_leaves_no_temporary_file )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   ASSERT_EQ( merge( { "-q", "-d", db.string(), fixture( "ompl-2.0.log" ).string() } ).status, 0 );
   const std::string before = read_file( db );
   const fs::path big = long_log( dir, "big.log", 400000, "big" );
   for( const int signal_number : { SIGTERM, SIGINT, SIGHUP } ) {
      const pid_t pid = spawn( { benchlog_exe().string(), "merge", "-q", "--replace", "-d", db.string(), big.string() }, dir / "r.out", dir / "r.err" );
      ASSERT_GT( pid, 0 ) << "cannot start benchlog";   // never kill( -1 )
      // Wait until the temporary database is being written.
      bool building = false;
      for( int i = 0; i < 3000 && !building; ++i ) {
         std::this_thread::sleep_for( std::chrono::milliseconds( 5 ) );
         for( const auto& e : fs::directory_iterator( dir.path() ) ) {
            const auto name = e.path().filename().string();
            building = building || ( name.find( ".benchlog-" ) != std::string::npos && name.find( "-journal" ) != std::string::npos );
         }
      }
      ::kill( pid, signal_number );
      const int status = wait_for( pid );
      EXPECT_TRUE( building ) << "the merge ended before it could be interrupted";
      EXPECT_EQ( status, 128 + signal_number ) << read_file( dir / "r.err" );
      EXPECT_EQ( read_file( db ), before );
      for( const auto& e : fs::directory_iterator( dir.path() ) ) {
         EXPECT_EQ( e.path().filename().string().find( ".benchlog-" ), std::string::npos ) << e.path() << " left after signal " << signal_number;
      }
   }
}

TEST( safety, standard_input )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   const process_result r = run( { benchlog_exe().string(), "merge", "-d", db.string(), "-" }, { fixture( "ompl-1.6-two-planners.log" ) } );
   EXPECT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( database( db ).query( "SELECT file FROM benchlog_logs" )[ 0 ][ 0 ].text, "<stdin>" );
   const process_result again = run( { benchlog_exe().string(), "merge", "-d", db.string(), "-" }, { fixture( "ompl-1.6-two-planners.log" ) } );
   EXPECT_EQ( again.status, 0 );
   EXPECT_NE( again.err.find( "already in the database" ), std::string::npos ) << again.err;
}

TEST( layout, version_table_and_schema )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   ASSERT_EQ( merge( { "-q", "-d", db.string(), fixture( "ompl-2.0.log" ).string() } ).status, 0 );
   const database d( db );
   EXPECT_EQ( d.scalar( "PRAGMA user_version" ), sqlite::current_layout_version );
   const table logs = d.read( "benchlog_logs" );
   ASSERT_EQ( logs.columns.size(), 4u );
   EXPECT_EQ( logs.columns[ 0 ].name, "hash" );
   EXPECT_EQ( logs.columns[ 3 ].name, "experimentid" );
   EXPECT_EQ( d.scalar( "SELECT experimentid FROM benchlog_logs" ), 1 );
   // create_schema on an empty database gives the reference's tables in its order.
   sqlite::connection c( ( dir / "empty.db" ).string() );
   sqlite::create_schema( c.get() );
   EXPECT_TRUE( sqlite::has_reference_tables( c.get() ) );
   EXPECT_EQ( sqlite::layout_version( c.get() ), sqlite::current_layout_version );
}

TEST( layout, a_newer_layout_is_refused )
{
   temp_dir dir;
   const fs::path db = dir / "bench.db";
   {
      sqlite::connection c( db.string() );
      c.execute( "PRAGMA user_version = 99" );
   }
   const std::string before = read_file( db );
   const process_result r = merge( { "-d", db.string(), fixture( "ompl-2.0.log" ).string() } );
   // Refused before anything is written (benchlog::migrate's check says 1; the writer's own, 3).
   EXPECT_TRUE( r.status == 1 || r.status == 3 ) << r.status;
   EXPECT_NE( r.err.find( "newer" ), std::string::npos ) << r.err;
   EXPECT_EQ( read_file( db ), before );
   // The writer refuses it too, for a database that changes between the check and the merge.
   sqlite::connection c( db.string() );
   sqlite::backend b( c );
   b.begin();
   EXPECT_THROW( b.ensure_schema(), storage::database_error );
   b.rollback();
}

TEST( exit_codes, usage_and_database_failures )
{
   temp_dir dir;
   EXPECT_EQ( merge( {} ).status, 2 );
   EXPECT_EQ( merge( { "-d", ( dir / "x.db" ).string() } ).status, 2 );
   EXPECT_EQ( merge( { fixture( "ompl-2.0.log" ).string() } ).status, 2 );
   EXPECT_EQ( merge( { "--no-such-option", "-d", ( dir / "x.db" ).string(), fixture( "ompl-2.0.log" ).string() } ).status, 2 );
   // A folder, a missing folder, a file that is not a database.
   EXPECT_EQ( merge( { "-d", dir.path().string(), fixture( "ompl-2.0.log" ).string() } ).status, 3 );
   EXPECT_EQ( merge( { "-d", ( dir / "missing" / "x.db" ).string(), fixture( "ompl-2.0.log" ).string() } ).status, 3 );
   write_file( dir / "garbage.db", std::string( 8192, 'x' ) );
   const process_result garbage = merge( { "-d", ( dir / "garbage.db" ).string(), fixture( "ompl-2.0.log" ).string() } );
   EXPECT_EQ( garbage.status, 3 );
   EXPECT_EQ( read_file( dir / "garbage.db" ), std::string( 8192, 'x' ) ) << "never touch what is not a database";
   // A missing log is a rejected log, with the I/O exit code of every command (command.hpp).
   EXPECT_EQ( merge( { "-q", "-d", ( dir / "ok.db" ).string(), ( dir / "nope.log" ).string() } ).status, 3 );
}

TEST( storage, sha256_known_answers )
{
   EXPECT_EQ( storage::sha256_hex( "" ), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855" );
   EXPECT_EQ( storage::sha256_hex( "abc" ), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad" );
   EXPECT_EQ( storage::sha256_hex( "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq" ), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1" );
   EXPECT_EQ( storage::sha256_hex( std::string( 1000000, 'a' ) ), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0" );
}

}  // namespace

}  // namespace benchlog::test
