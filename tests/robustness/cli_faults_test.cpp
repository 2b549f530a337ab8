// I/O faults under the CLI itself: the fault VFS preloaded into `benchlog merge
// --replace` (a temporary database beside the target, renamed into place only if
// every log merged) and `benchlog migrate`, with the k-th write, sync, read or
// delete failing. Whatever happens: exit 0 or 3 (no signal, no hang), no file left
// behind, and the target either byte for byte as before or the complete result.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fault_sweep.hpp"
#include "process.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using benchlog::test::fault_kinds;
using benchlog::test::fault_plan;
using benchlog::test::read_bytes;
using benchlog::test::read_state;
using benchlog::test::state;
using temp_dir = benchlog::test::memory_dir;

constexpr bool sanitized = benchlog::test::under_address_sanitizer;

constexpr int crashed = -3;
constexpr int timed_out = -2;

// Runs benchlog with the fault library preloaded (plan empty: count only); the
// counts of the run in `counts`, stdout and stderr in `output`. Its $TMPDIR is the folder
// "tmp" beside `output`: what a failed or killed merge leaves goes with the test's folder.
int run_with_faults( const std::vector< std::string >& args, const std::string& plan, const fs::path& output, const fs::path& counts )
{
   std::vector< std::string > argv{ benchlog::test::benchlog_exe().string() };
   argv.insert( argv.end(), args.begin(), args.end() );
   const fs::path tmp = output.parent_path() / "tmp";
   fs::create_directories( tmp );
   benchlog::test::process_options o;
   o.env = { std::string( "LD_PRELOAD=" ) + BENCHLOG_FAULT_PRELOAD, "BENCHLOG_FAULT_COUNTS=" + counts.string(), "TMPDIR=" + tmp.string() };
   if( !plan.empty() ) {
      o.env.push_back( "BENCHLOG_FAULT=" + plan );
   }
   o.drop_env = { "LD_PRELOAD=", "BENCHLOG_FAULT" };
   o.timeout_seconds = 60;
   o.merge_stderr = true;
   const auto r = benchlog::test::run( argv, o );
   std::ofstream( output, std::ios::binary ) << r.out;
   return r.timed_out ? timed_out : r.status < 0 || r.signal != 0 ? crashed : r.status;
}

// write sync truncate read delete bytes injected
std::vector< std::uint64_t > read_counts( const fs::path& p )
{
   std::ifstream in( p );
   std::vector< std::uint64_t > out;
   std::uint64_t v = 0;
   while( in >> v ) {
      out.push_back( v );
   }
   return out;
}

std::set< std::string > names_in( const fs::path& dir )
{
   std::set< std::string > out;
   for( const auto& e : fs::directory_iterator( dir ) ) {
      out.insert( e.path().filename().string() );
   }
   return out;
}

// The fault plans of a sweep: for each fault kind, every k up to the calls counted
// (or `limit` points spread over them), and write budgets across the bytes written.
std::vector< std::pair< std::string, fault_plan > > plans( const std::vector< std::uint64_t >& calls, std::uint64_t limit )
{
   std::vector< std::pair< std::string, fault_plan > > out;
   for( const auto& kind : fault_kinds ) {
      if( !kind.sticky && kind.op != benchlog::test::fault_op::read ) {
         continue;   // a one-off write/sync/delete error ends like a lasting one (vfs_faults_test)
      }
      for( const std::uint64_t k : benchlog::test::fault_points( calls[ std::size_t( kind.op ) ], limit ) ) {
         fault_plan p;
         p.op = kind.op;
         p.nth = k;
         p.code = kind.code;
         p.sticky = kind.sticky;
         out.emplace_back( kind.name, p );
      }
   }
   for( std::uint64_t b = 0; b <= calls[ 5 ]; b += std::max< std::uint64_t >( 1, calls[ 5 ] / limit ) ) {
      fault_plan p;
      p.write_budget = b;
      out.emplace_back( "disk full after N bytes", p );
   }
   return out;
}

void make_database_from_sql( const fs::path& db, const fs::path& sql_file )
{
   sqlite3* c = nullptr;
   ASSERT_EQ( sqlite3_open_v2( db.c_str(), &c, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr ), SQLITE_OK );
   const std::string sql = read_bytes( sql_file );
   ASSERT_EQ( sqlite3_exec( c, sql.c_str(), nullptr, nullptr, nullptr ), SQLITE_OK ) << sqlite3_errmsg( c );
   sqlite3_close( c );
}

}  // namespace

TEST( cli_faults, merge_replace_leaves_the_target_or_replaces_it_whole )
{
   if( sanitized ) {
      GTEST_SKIP() << "LD_PRELOAD of an uninstrumented library under AddressSanitizer";
   }
   temp_dir dir;
   fs::create_directory( dir / "db" );
   const fs::path target = dir / "db" / "target.db";
   const fs::path log = dir / "log.log";
   fs::copy_file( benchlog::test::fixtures_dir() / "valid" / "produce-default.log", log );
   const fs::path good = benchlog::test::fixtures_dir() / "valid" / "ompl-1.6-two-planners.log";
   ASSERT_EQ( run_with_faults( { "merge", "-q", "-d", target.string(), good.string() }, "", dir / "out", dir / "counts" ), 0 ) << read_bytes( dir / "out" );
   const std::string original = read_bytes( target );
   const std::set< std::string > files = names_in( dir / "db" );

   const std::vector< std::string > args{ "merge", "-q", "--replace", "-d", target.string(), log.string() };
   ASSERT_EQ( run_with_faults( args, "", dir / "out", dir / "counts" ), 0 ) << read_bytes( dir / "out" );
   const auto calls = read_counts( dir / "counts" );
   ASSERT_EQ( calls.size(), 7u );
   const state replaced = read_state( target );
   ASSERT_EQ( replaced.integrity, "ok" );

   int points = 0;
   int failed = 0;
   int done = 0;
   for( const auto& [ what, plan ] : plans( calls, 25 ) ) {
      benchlog::test::write_bytes( target, original );
      const std::string where = what + " at " + benchlog::test::format_fault_plan( plan );
      const int code = run_with_faults( args, benchlog::test::format_fault_plan( plan ), dir / "out", dir / "counts" );
      ++points;
      // A zero-filled short read of the target's header reads as "file is not a
      // database", which is exit 1 (spec/database.md); any other fault is exit 3.
      const bool short_read = plan.code == SQLITE_IOERR_SHORT_READ;
      ASSERT_TRUE( code == 0 || code == 3 || ( code == 1 && short_read ) ) << where << ": exit " << code << "\n" << read_bytes( dir / "out" ).substr( 0, 2000 );
      ASSERT_EQ( names_in( dir / "db" ), files ) << where << ": files left behind";
      if( code != 0 ) {
         ++failed;
         ASSERT_FALSE( read_bytes( dir / "out" ).empty() ) << where << ": exit 3 without a message";
         ASSERT_EQ( read_bytes( target ), original ) << where << ": exit " << code << " but the target changed";
      }
      else {
         ++done;
         const state s = read_state( target );
         ASSERT_EQ( s.integrity, "ok" ) << where;
         ASSERT_TRUE( s == replaced ) << where << ": exit 0 but not the new database: " << benchlog::test::first_difference( s, replaced );
      }
   }
   std::cout << "[ cli vfs  ] merge --replace: " << points << " fault points (" << calls[ 0 ] << " writes, " << calls[ 1 ] << " syncs, " << calls[ 3 ] << " reads, " << calls[ 4 ]
             << " deletes, " << calls[ 5 ] << " bytes): " << failed << " exit 3 (or 1 for a short read) with the target unchanged, " << done << " exit 0 with the new database\n";
}

TEST( cli_faults, migrate_leaves_a_database_that_migrates_to_the_same_result )
{
   if( sanitized ) {
      GTEST_SKIP() << "LD_PRELOAD of an uninstrumented library under AddressSanitizer";
   }
   temp_dir dir;
   fs::create_directory( dir / "db" );
   const fs::path initial = dir / "initial.db";
   const fs::path target = dir / "db" / "target.db";
   make_database_from_sql( initial, benchlog::test::fixtures_dir() / "db" / "ompl-1.x.sql" );
   const std::vector< std::string > args{ "migrate", "-q", target.string() };
   fs::copy_file( initial, target );
   ASSERT_EQ( run_with_faults( args, "", dir / "out", dir / "counts" ), 0 ) << read_bytes( dir / "out" );
   const auto calls = read_counts( dir / "counts" );
   ASSERT_EQ( calls.size(), 7u );
   const state migrated = read_state( target );
   ASSERT_EQ( migrated.integrity, "ok" );
   const std::set< std::string > files = names_in( dir / "db" );

   int points = 0;
   int failed = 0;
   int stale_journals = 0;
   for( const auto& [ what, plan ] : plans( calls, 25 ) ) {
      benchlog::test::copy_database( initial, target );
      const std::string where = what + " at " + benchlog::test::format_fault_plan( plan );
      const int code = run_with_faults( args, benchlog::test::format_fault_plan( plan ), dir / "out", dir / "counts" );
      ++points;
      const bool short_read = plan.code == SQLITE_IOERR_SHORT_READ;   // exit 1 "not a database", as above
      ASSERT_TRUE( code == 0 || code == 3 || ( code == 1 && short_read ) ) << where << ": exit " << code << "\n" << read_bytes( dir / "out" ).substr( 0, 2000 );
      const state s = read_state( target );   // rolls a hot journal back, as the next reader would
      ASSERT_EQ( s.integrity, "ok" ) << where;
      // A failed rollback may leave a journal with its header zeroed: not hot, it is
      // ignored by readers and reused by the next writer. Anything else is debris.
      auto names = names_in( dir / "db" );
      const fs::path journal = target.string() + "-journal";
      if( names.count( journal.filename().string() ) > 0 && code != 0 ) {
         ASSERT_EQ( read_bytes( journal ).substr( 0, 8 ), std::string( 8, '\0' ) ) << where << ": a journal that is hot after a reader opened the database";
         names.erase( journal.filename().string() );
         ++stale_journals;
      }
      ASSERT_EQ( names, files ) << where << ": files left behind";
      if( code == 0 ) {
         ASSERT_TRUE( s == migrated ) << where << ": exit 0 but not the migrated database: " << benchlog::test::first_difference( s, migrated );
         continue;
      }
      ++failed;
      ASSERT_FALSE( read_bytes( dir / "out" ).empty() ) << where << ": exit " << code << " without a message";
      ASSERT_EQ( run_with_faults( args, "", dir / "out", dir / "counts" ), 0 ) << where << ": the next migrate failed: " << read_bytes( dir / "out" );
      const state again = read_state( target );
      ASSERT_TRUE( again == migrated ) << where << ": the next migrate gave another result: " << benchlog::test::first_difference( again, migrated );
      ASSERT_EQ( names_in( dir / "db" ), files ) << where << ": files left behind after the next migrate";
   }
   std::cout << "[ cli vfs  ] migrate: " << points << " fault points (" << calls[ 0 ] << " writes, " << calls[ 1 ] << " syncs, " << calls[ 3 ] << " reads, " << calls[ 4 ] << " deletes, "
             << calls[ 5 ] << " bytes): " << failed << " exit 3 (or 1 for a short read), all migrated to the same result by the next run; " << stale_journals << " left a journal that is not hot\n";
}
