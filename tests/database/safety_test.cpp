// Nothing lost or half-written (spec/database.md, "Merging"): a broken log adds
// nothing, re-merging adds nothing, concurrent writers both succeed, --replace
// keeps the old database unless every log merged, a killed merge leaves the
// database as it was; and the command line's exit codes.
#include <gtest/gtest.h>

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
   // Each log's runs are contiguous: one transaction each.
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
   const process_result r = run( { benchlog_exe().string(), "merge", "-d", db.string(), "-" }, fixture( "ompl-1.6-two-planners.log" ).string() );
   EXPECT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( database( db ).query( "SELECT file FROM benchlog_logs" )[ 0 ][ 0 ].text, "<stdin>" );
   const process_result again = run( { benchlog_exe().string(), "merge", "-d", db.string(), "-" }, fixture( "ompl-1.6-two-planners.log" ).string() );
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
   // A missing log is a rejected log.
   EXPECT_EQ( merge( { "-q", "-d", ( dir / "ok.db" ).string(), ( dir / "nope.log" ).string() } ).status, 1 );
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
