// I/O faults injected under benchlog's own SQLite connections (fault_vfs.hpp): the
// k-th write, sync, truncate, read or delete of a merge or a migration fails, for
// every k the operation reaches (a dense sample where there are many). After each
// fault the files are reopened without faults: PRAGMA integrity_check is ok and the
// database is exactly as before or holds the whole log (or, for migrate, finishes
// to the same result), the API reported the failure as an error (no other
// exception, no crash), and the next faultless merge or migration succeeds.
#include <gtest/gtest.h>

#include <sqlite3.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "benchlog/migrate.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "fault_sweep.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using benchlog::test::copy_database;
using benchlog::test::describe;
using benchlog::test::fault_counts;
using benchlog::test::fault_kinds;
using benchlog::test::fault_op;
using benchlog::test::fault_plan;
using benchlog::test::fault_points;
using benchlog::test::first_difference;
using benchlog::test::read_state;
using benchlog::test::remove_database;
using benchlog::test::state;
using temp_dir = benchlog::test::memory_dir;   // in memory when possible: every commit syncs

// How the code under test ended.
struct outcome {
   bool failed = false;       // it reported a failure (summary or database_error)
   bool unexpected = false;   // an exception other than the documented ones escaped
   bool merged = false;       // merge: the log's result is "merged"
   bool duplicate = false;    // merge: already in the database
   std::string message;
};

struct merge_setup {
   int cache_pages = 0;   // PRAGMA cache_size for the writer's connection (0: SQLite's default)
};

// What `benchlog merge` does with one log (and `--views`), through the public API.
outcome merge_one( const fs::path& db, const fs::path& log, const merge_setup& setup, bool views = false )
{
   outcome o;
   try {
      benchlog::sqlite::connection c( db.string() );
      if( setup.cache_pages > 0 ) {
         c.execute( "PRAGMA cache_size = " + std::to_string( setup.cache_pages ) );
      }
      benchlog::sqlite::backend b( c );
      b.begin();
      b.ensure_schema();
      b.commit();
      benchlog::storage::merge_options options;
      options.jobs = 1;
      const auto summary = benchlog::storage::merge_logs( b, { log.string() }, options );
      o.failed = summary.database_failed;
      o.message = summary.database_error;
      o.merged = summary.logs.size() == 1 && summary.logs.front().outcome == benchlog::storage::log_outcome::merged;
      o.duplicate = summary.logs.size() == 1 && summary.logs.front().outcome == benchlog::storage::log_outcome::duplicate;
      if( views && !o.failed && !o.merged ) {
         b.update_views();
      }
      if( !o.failed && !o.merged && !o.duplicate ) {
         o.unexpected = true;
         o.message = "the log was not merged and no database failure was reported";
      }
   }
   catch( const benchlog::storage::database_error& e ) {
      o.failed = true;
      o.message = e.what();
   }
   catch( const std::exception& e ) {
      o.unexpected = true;
      o.message = e.what();
   }
   return o;
}

outcome migrate_one( const fs::path& db )
{
   outcome o;
   try {
      benchlog::migrate::migrate_file( db.string() );
   }
   catch( const benchlog::migrate::error& e ) {
      o.failed = true;
      o.message = e.what();
   }
   catch( const std::exception& e ) {
      o.unexpected = true;
      o.message = e.what();
   }
   return o;
}

// Totals of a sweep, for the report and spec/robustness.md.
struct tally {
   int points = 0;
   int reported = 0;          // the API reported a failure
   int injected_silent = 0;   // a fault was injected but the merge succeeded (SQLite recovered)
   int as_before = 0;
   int whole = 0;
   int stale_views = 0;       // the whole log, the views of before: their update failed after the log's commit
   int commit_unknown = 0;    // the log's commit reported a failure, yet the log is in (whole)
};

void print( const std::string& scenario, const std::string& kind, std::uint64_t calls, const tally& t, const char* unit = "calls" )
{
   std::cout << "[ vfs      ] " << scenario << ", " << kind << ": " << calls << " " << unit << ", " << t.points << " points, " << t.reported << " failures reported, "
             << t.injected_silent << " recovered by SQLite, " << t.as_before << " as before, " << t.whole << " with the whole log";
   if( t.stale_views > 0 ) {
      std::cout << " (" << t.stale_views << " of them with the views not recreated)";
   }
   if( t.commit_unknown > 0 ) {
      std::cout << "; " << t.commit_unknown << " times the log's commit failed but the log is in";
   }
   std::cout << "\n";
}

std::string big_log( std::size_t runs )
{
   std::string text = "Experiment spill\nRunning on faulthost\nStarting at 2026-12-13T03:00:00.000000\n<<<|\n|>>>\n"
                      "5 seconds per run\n1 seconds spent to collect the data\n1 planners\ngeometric_RRT\n0 common properties\n"
                      "3 properties for each run\nsolved BOOLEAN\ntime REAL\nmemory INTEGER\n" +
                      std::to_string( runs ) + " runs\n";
   for( std::size_t i = 0; i < runs; ++i ) {
      text += std::to_string( i % 2 ) + "; 0." + std::to_string( 100000 + i ) + "; " + std::to_string( i * 7 ) + "; \n";
   }
   return text + ".\n";
}

enum class start { new_file, one_log, one_log_wal };

struct scenario {
   const char* name;
   start from;
   merge_setup setup;
   bool big;                  // the spill log (pages written to the database before commit)
   std::uint64_t max_points;  // per fault kind
};

void sweep_merge( const scenario& sc )
{
   benchlog::test::install_fault_vfs();
   temp_dir dir;
   const fs::path initial = dir / "initial.db";
   const fs::path db = dir / "target.db";
   const fs::path log = dir / "log.log";
   if( sc.big ) {
      benchlog::test::write_bytes( log, big_log( 3000 ) );
   }
   else {
      fs::copy_file( benchlog::test::fixtures_dir() / "valid" / "produce-default.log", log );
   }
   if( sc.from != start::new_file ) {
      const fs::path good = benchlog::test::fixtures_dir() / "valid" / "ompl-1.6-two-planners.log";
      ASSERT_TRUE( merge_one( initial, good, {} ).merged );
      if( sc.from == start::one_log_wal ) {
         sqlite3* c = nullptr;
         ASSERT_EQ( sqlite3_open_v2( initial.c_str(), &c, SQLITE_OPEN_READWRITE, "unix" ), SQLITE_OK );
         ASSERT_EQ( sqlite3_exec( c, "PRAGMA journal_mode = WAL", nullptr, nullptr, nullptr ), SQLITE_OK );
         sqlite3_close( c );
      }
   }
   // "As before": for a new file, also what a failure may leave of it: an empty
   // file (opened, nothing written) or the layout without a log (the CLI commits
   // the schema first, so that the file is a database even if no log merges).
   std::vector< state > before{ read_state( initial ) };
   if( sc.from == start::new_file ) {
      benchlog::test::write_bytes( db, "" );
      before.push_back( read_state( db ) );
      remove_database( db );
      benchlog::sqlite::connection c( db.string() );
      benchlog::sqlite::backend b( c );
      b.begin();
      b.ensure_schema();
      b.commit();
      before.push_back( read_state( db ) );
   }

   // The faultless merge: what "whole" is, and how many calls each operation gets.
   copy_database( initial, db );
   benchlog::test::arm_faults( {} );
   const outcome clean = merge_one( db, log, sc.setup );
   const fault_counts calls = benchlog::test::current_fault_counts();
   benchlog::test::disarm_faults();
   ASSERT_TRUE( clean.merged ) << clean.message;
   const state whole = read_state( db );
   ASSERT_EQ( whole.integrity, "ok" );
   ASSERT_TRUE( std::find( before.begin(), before.end(), whole ) == before.end() );

   auto check_point = [ & ]( const fault_plan& plan, const std::string& what, tally& t ) {
      copy_database( initial, db );
      benchlog::test::arm_faults( plan );
      const outcome o = merge_one( db, log, sc.setup );
      const fault_counts after_counts = benchlog::test::current_fault_counts();
      benchlog::test::disarm_faults();
      ++t.points;
      const std::string where = std::string( sc.name ) + ", " + what + " at " + benchlog::test::format_fault_plan( plan );
      ASSERT_FALSE( o.unexpected ) << where << ": " << o.message;
      const state s = read_state( db );
      ASSERT_EQ( s.integrity, "ok" ) << where;
      if( o.failed ) {
         ++t.reported;
         ASSERT_FALSE( o.message.empty() ) << where << ": a failure without a message";
      }
      else if( after_counts.injected > 0 ) {
         ++t.injected_silent;
      }
      if( std::find( before.begin(), before.end(), s ) != before.end() && !o.merged ) {
         ++t.as_before;
      }
      else if( s == whole ) {
         ++t.whole;
         t.commit_unknown += o.merged ? 0 : 1;
      }
      else if( o.failed && s.same_data( whole ) && std::any_of( before.begin(), before.end(), [ & ]( const state& b ) { return b.views == s.views; } ) ) {
         // The log committed, then recreating the views (their own transaction) failed:
         // reported, and the views are those of before until the next merge or --views.
         ++t.whole;
         ++t.stale_views;
         t.commit_unknown += o.merged ? 0 : 1;
      }
      else {
         FAIL() << where << ": neither as before nor with the whole log (" << ( o.failed ? "failure reported: " + o.message : std::string( "success reported" ) ) << ")\n  before: " << describe( before.front() ) << "\n  whole:  " << describe( whole ) << "\n  now:    " << describe( s ) << "\n  differs from whole in " << first_difference( s, whole );
      }
      // Still usable: the next faultless merge (with --views: a log already merged
      // adds nothing, so nothing else recreates the views) leaves the whole log.
      const outcome again = merge_one( db, log, sc.setup, true );
      ASSERT_FALSE( again.failed || again.unexpected ) << where << ": the next merge failed: " << again.message;
      const state repaired = read_state( db );
      ASSERT_TRUE( repaired == whole ) << where << ": the next merge did not leave the whole log: " << first_difference( repaired, whole );
   };

   for( const auto& kind : fault_kinds ) {
      tally t;
      for( const std::uint64_t k : fault_points( calls[ kind.op ], sc.max_points ) ) {
         fault_plan plan;
         plan.op = kind.op;
         plan.nth = k;
         plan.code = kind.code;
         plan.sticky = kind.sticky;
         check_point( plan, kind.name, t );
         if( ::testing::Test::HasFatalFailure() ) {
            return;
         }
      }
      print( sc.name, kind.name, calls[ kind.op ], t );
      if( kind.op == fault_op::write && kind.sticky ) {
         EXPECT_GT( t.reported, 0 ) << kind.name << ": no fault reached the code under test";
      }
   }
   // A full disk by bytes: the write that crosses the budget is torn. 64 budgets put
   // one inside every page write (the steps are below the 4 KiB page).
   tally t;
   const std::uint64_t step = std::max< std::uint64_t >( 1, calls.bytes_written / 64 );
   for( std::uint64_t budget = 0; budget <= calls.bytes_written; budget += step ) {
      fault_plan plan;
      plan.write_budget = budget;
      check_point( plan, "disk full after N bytes", t );
      if( ::testing::Test::HasFatalFailure() ) {
         return;
      }
   }
   print( sc.name, "disk full after N bytes", calls.bytes_written, t, "bytes" );
}

}  // namespace

TEST( vfs_faults, merge_into_a_new_database )
{
   sweep_merge( { "new database", start::new_file, {}, false, 150 } );
}

TEST( vfs_faults, merge_into_a_database_with_one_log )
{
   sweep_merge( { "database with one log", start::one_log, {}, false, 150 } );
}

TEST( vfs_faults, merge_into_a_database_in_wal_mode )
{
   sweep_merge( { "database with one log, WAL", start::one_log_wal, {}, false, 150 } );
}

// A small page cache: the transaction spills pages into the database file before
// its commit, so a rollback has to restore them from the journal.
TEST( vfs_faults, merge_with_cache_spill )
{
   sweep_merge( { "database with one log, cache spill", start::one_log, { 8 }, true, 100 } );
}

// migrate_file upgrades in place, step by step: after a fault, the database passes
// integrity_check, is in a layout migrate knows (the steps before the fault
// committed, the one in flight rolled back), and the next migration finishes with
// the result of a faultless one.
TEST( vfs_faults, migrate )
{
   benchlog::test::install_fault_vfs();
   for( const char* fixture : { "ompl-1.x", "moveit-legacy" } ) {
      temp_dir dir;
      const fs::path initial = dir / "initial.db";
      const fs::path db = dir / "target.db";
      {
         sqlite3* c = nullptr;
         ASSERT_EQ( sqlite3_open_v2( initial.c_str(), &c, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "unix" ), SQLITE_OK );
         const std::string sql = benchlog::test::read_bytes( benchlog::test::fixtures_dir() / "db" / ( std::string( fixture ) + ".sql" ) );
         ASSERT_EQ( sqlite3_exec( c, sql.c_str(), nullptr, nullptr, nullptr ), SQLITE_OK ) << sqlite3_errmsg( c );
         sqlite3_close( c );
      }
      copy_database( initial, db );
      benchlog::test::arm_faults( {} );
      const outcome clean = migrate_one( db );
      const fault_counts calls = benchlog::test::current_fault_counts();
      benchlog::test::disarm_faults();
      ASSERT_FALSE( clean.failed || clean.unexpected ) << clean.message;
      const state migrated = read_state( db );
      ASSERT_EQ( migrated.integrity, "ok" );
      const state original = read_state( initial );

      for( const auto& kind : fault_kinds ) {
         tally t;
         for( const std::uint64_t k : fault_points( calls[ kind.op ], 120 ) ) {
            fault_plan plan;
            plan.op = kind.op;
            plan.nth = k;
            plan.code = kind.code;
            plan.sticky = kind.sticky;
            copy_database( initial, db );
            benchlog::test::arm_faults( plan );
            const outcome o = migrate_one( db );
            const fault_counts after_counts = benchlog::test::current_fault_counts();
            benchlog::test::disarm_faults();
            ++t.points;
            const std::string where = std::string( fixture ) + ", " + kind.name + " at " + benchlog::test::format_fault_plan( plan );
            ASSERT_FALSE( o.unexpected ) << where << ": " << o.message;
            const state s = read_state( db );
            ASSERT_EQ( s.integrity, "ok" ) << where;
            if( o.failed ) {
               ++t.reported;
               const auto layout = benchlog::migrate::detect_file( db.string() ).kind;
               ASSERT_NE( layout, benchlog::migrate::layout::unknown ) << where << ": " << o.message;
            }
            else {
               t.injected_silent += after_counts.injected > 0 ? 1 : 0;
               ASSERT_TRUE( s == migrated ) << where << ": success reported, but not the migrated database";
            }
            t.as_before += s == original ? 1 : 0;
            t.whole += s == migrated ? 1 : 0;
            const outcome again = migrate_one( db );
            ASSERT_FALSE( again.failed || again.unexpected ) << where << ": the next migration failed: " << again.message;
            ASSERT_TRUE( read_state( db ) == migrated ) << where << ": the next migration did not give the faultless result";
         }
         print( std::string( "migrate " ) + fixture, kind.name, calls[ kind.op ], t );
         if( kind.op == fault_op::write && kind.sticky ) {
            EXPECT_GT( t.reported, 0 ) << kind.name << ": no fault reached the code under test";
         }
      }
   }
}

// merge_database_file (`benchlog merge -d DB source.db`): the source is migrated in a
// temporary copy, then its rows go into the target in one transaction with the views.
// After a fault the target is as before or holds the whole source, and the source is
// byte for byte unchanged.
TEST( vfs_faults, merge_a_database_into_a_database_with_one_log )
{
   benchlog::test::install_fault_vfs();
   temp_dir dir;
   const fs::path source = dir / "source.db";
   const fs::path initial = dir / "initial.db";
   const fs::path db = dir / "target.db";
   {
      sqlite3* c = nullptr;
      ASSERT_EQ( sqlite3_open_v2( source.c_str(), &c, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "unix" ), SQLITE_OK );
      const std::string sql = benchlog::test::read_bytes( benchlog::test::fixtures_dir() / "db" / "ompl-1.x.sql" );
      ASSERT_EQ( sqlite3_exec( c, sql.c_str(), nullptr, nullptr, nullptr ), SQLITE_OK ) << sqlite3_errmsg( c );
      sqlite3_close( c );
   }
   const std::string source_bytes = benchlog::test::read_bytes( source );
   // The source's migrated copy goes to TMPDIR: here too (memory), or every step syncs to disk.
   const char* old_tmpdir = std::getenv( "TMPDIR" );
   const bool had_tmpdir = old_tmpdir != nullptr;
   const std::string saved_tmpdir = had_tmpdir ? old_tmpdir : "";
   ::setenv( "TMPDIR", ( dir / "" ).c_str(), 1 );
   struct restore_tmpdir {
      bool had;
      std::string value;
      ~restore_tmpdir()
      {
         if( had ) {
            ::setenv( "TMPDIR", value.c_str(), 1 );
         }
         else {
            ::unsetenv( "TMPDIR" );
         }
      }
   } restore{ had_tmpdir, saved_tmpdir };
   ASSERT_TRUE( merge_one( initial, benchlog::test::fixtures_dir() / "valid" / "ompl-1.6-two-planners.log", {} ).merged );
   const state before = read_state( initial );

   auto merge_database = [ & ]() {
      outcome o;
      try {
         benchlog::migrate::merge_database_file( db.string(), source.string() );
      }
      catch( const benchlog::migrate::error& e ) {
         o.failed = true;
         o.message = e.what();
      }
      catch( const std::exception& e ) {
         o.unexpected = true;
         o.message = e.what();
      }
      return o;
   };
   copy_database( initial, db );
   benchlog::test::arm_faults( {} );
   const outcome clean = merge_database();
   const fault_counts calls = benchlog::test::current_fault_counts();
   benchlog::test::disarm_faults();
   ASSERT_FALSE( clean.failed || clean.unexpected ) << clean.message;
   const state whole = read_state( db );
   ASSERT_EQ( whole.integrity, "ok" );
   ASSERT_FALSE( whole == before );

   for( const auto& kind : fault_kinds ) {
      tally t;
      for( const std::uint64_t k : fault_points( calls[ kind.op ], 120 ) ) {
         fault_plan plan;
         plan.op = kind.op;
         plan.nth = k;
         plan.code = kind.code;
         plan.sticky = kind.sticky;
         copy_database( initial, db );
         benchlog::test::arm_faults( plan );
         const outcome o = merge_database();
         const fault_counts after_counts = benchlog::test::current_fault_counts();
         benchlog::test::disarm_faults();
         ++t.points;
         const std::string where = std::string( kind.name ) + " at " + benchlog::test::format_fault_plan( plan );
         ASSERT_FALSE( o.unexpected ) << where << ": " << o.message;
         ASSERT_EQ( benchlog::test::read_bytes( source ), source_bytes ) << where << ": the source changed";
         const state s = read_state( db );
         ASSERT_EQ( s.integrity, "ok" ) << where;
         if( o.failed ) {
            ++t.reported;
         }
         else {
            t.injected_silent += after_counts.injected > 0 ? 1 : 0;
            ASSERT_TRUE( s == whole ) << where << ": success reported, but not the merged database: " << first_difference( s, whole );
         }
         if( s == before ) {
            ++t.as_before;
         }
         else if( s == whole ) {
            ++t.whole;
         }
         else {
            FAIL() << where << ": neither as before nor with the whole source (" << o.message << ")\n  before: " << describe( before ) << "\n  whole:  " << describe( whole ) << "\n  now:    " << describe( s ) << "\n  differs from whole in " << first_difference( s, whole );
         }
         const outcome again = merge_database();
         ASSERT_FALSE( again.failed || again.unexpected ) << where << ": the next merge failed: " << again.message;
         ASSERT_TRUE( read_state( db ) == whole ) << where << ": the next merge did not give the faultless result";
      }
      print( "merge a database", kind.name, calls[ kind.op ], t );
      if( kind.op == fault_op::write && kind.sticky ) {
         EXPECT_GT( t.reported, 0 ) << kind.name << ": no fault reached the code under test";
      }
   }
}
