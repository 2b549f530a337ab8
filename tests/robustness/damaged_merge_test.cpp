// Thousands of randomly damaged logs merged in process through the storage API
// (what `benchlog merge` runs) into one database: a rejected log leaves no trace, a
// merged one is there whole, the database passes integrity_check, and the merge
// never accepts what the validator rejects. Deterministic (fixed seed).
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "benchlog/document.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "damage.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using benchlog::test::slurp;

std::vector< std::string > seeds()
{
   std::vector< std::string > out;
   for( const auto& dir : { benchlog::test::fixtures_dir() / "valid", benchlog::test::shared_dir() / "corpus" / "dialects" } ) {
      for( const auto& f : benchlog::test::files_in( dir, ".log" ) ) {
         const std::string text = slurp( f );
         if( text.size() < 200000 ) {
            out.push_back( text );
         }
      }
   }
   return out;
}

// Row counts of every table and the benchlog_logs rows: what "no trace" compares.
struct snapshot {
   std::map< std::string, long long > rows;
   std::vector< std::string > logs;
   bool operator==( const snapshot& o ) const { return rows == o.rows && logs == o.logs; }
};

snapshot take_snapshot( sqlite3* db )
{
   snapshot s;
   auto each = [ & ]( const std::string& sql, auto&& f ) {
      sqlite3_stmt* st = nullptr;
      if( sqlite3_prepare_v2( db, sql.c_str(), -1, &st, nullptr ) != SQLITE_OK ) {
         ADD_FAILURE() << sql << ": " << sqlite3_errmsg( db );
         return;
      }
      while( sqlite3_step( st ) == SQLITE_ROW ) {
         f( st );
      }
      sqlite3_finalize( st );
   };
   std::vector< std::string > tables;
   each( "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", [ & ]( sqlite3_stmt* st ) { tables.push_back( reinterpret_cast< const char* >( sqlite3_column_text( st, 0 ) ) ); } );
   for( const auto& t : tables ) {
      each( "SELECT count(*) FROM \"" + t + "\"", [ & ]( sqlite3_stmt* st ) { s.rows[ t ] = sqlite3_column_int64( st, 0 ); } );
   }
   each( "SELECT hash || '|' || file || '|' || experimentid FROM benchlog_logs ORDER BY hash", [ & ]( sqlite3_stmt* st ) { s.logs.push_back( reinterpret_cast< const char* >( sqlite3_column_text( st, 0 ) ) ); } );
   return s;
}

std::string integrity( sqlite3* db )
{
   sqlite3_stmt* st = nullptr;
   sqlite3_prepare_v2( db, "PRAGMA integrity_check", -1, &st, nullptr );
   std::string out;
   while( sqlite3_step( st ) == SQLITE_ROW ) {
      out += reinterpret_cast< const char* >( sqlite3_column_text( st, 0 ) );
   }
   sqlite3_finalize( st );
   return out;
}

std::uint64_t runs_in( const benchlog::document& doc )
{
   std::uint64_t n = 0;
   for( const auto& p : doc.planners ) {
      n += p.runs.size();
   }
   return n;
}

// Under the sanitizers every log takes several times longer: fewer rounds there.
constexpr bool sanitized = benchlog::test::under_address_sanitizer;

}  // namespace

TEST( damaged_merge, thousands_of_damaged_logs_whole_or_not_at_all )
{
   const auto inputs = seeds();
   ASSERT_FALSE( inputs.empty() ) << "no seed logs found";
   // The database grows to about 32 MB (megabyte lines in merged logs): in memory only
   // where there is ample room (a container's /dev/shm may be 64 MB).
   std::error_code ec;
   const bool roomy_shm = fs::is_directory( "/dev/shm" ) && fs::space( "/dev/shm", ec ).available > ( std::uintmax_t( 512 ) << 20 );
   using benchlog::test::temp_dir;
   const temp_dir dir( "benchlog-damaged-merge", roomy_shm ? temp_dir::where::memory : temp_dir::where::tmpdir );
   const fs::path db_path = dir / "target.db";
   const fs::path log_path = dir / "damaged.log";

   benchlog::sqlite::connection c( db_path.string() );
   benchlog::sqlite::backend db( c );
   db.begin();
   db.ensure_schema();
   db.commit();
   benchlog::storage::merge_options options;
   options.jobs = 1;
   options.allow_duplicates = true;   // damage that changes nothing must still merge, not be skipped
   options.views = false;             // recreated once at the end, as a merge of many logs does

   std::mt19937_64 rng( 20261214 );
   const int rounds = sanitized ? 800 : 3000;
   std::size_t merged = 0;
   std::size_t rejected = 0;
   std::size_t valid_but_rejected = 0;
   for( int round = 0; round < rounds; ++round ) {
      std::string what;
      const std::string damaged = benchlog::test::damage( inputs[ std::size_t( round ) % inputs.size() ], rng, what );
      std::ofstream( log_path, std::ios::binary | std::ios::trunc ) << damaged;
      const std::string where = "round " + std::to_string( round ) + " (" + what + ")";
      const snapshot before = take_snapshot( c.get() );
      benchlog::storage::merge_summary summary;
      try {
         summary = benchlog::storage::merge_logs( db, { log_path.string() }, options );
      }
      catch( const std::exception& e ) {
         FAIL() << where << ": merge_logs threw " << e.what();
      }
      ASSERT_FALSE( summary.database_failed ) << where << ": " << summary.database_error;
      ASSERT_EQ( summary.logs.size(), 1u );
      const auto& r = summary.logs.front();
      const snapshot after = take_snapshot( c.get() );
      const benchlog::read_result reference = benchlog::read_string( damaged, log_path.string() );
      if( r.outcome == benchlog::storage::log_outcome::merged ) {
         ++merged;
         ASSERT_TRUE( reference.report.valid() ) << where << ": merged a log the validator rejects";
         EXPECT_EQ( after.rows.at( "experiments" ), before.rows.at( "experiments" ) + 1 ) << where;
         EXPECT_EQ( std::uint64_t( after.rows.at( "runs" ) - before.rows.at( "runs" ) ), r.runs ) << where;
         EXPECT_EQ( r.runs, runs_in( reference.doc ) ) << where << ": not every run of the log was stored";
         EXPECT_EQ( std::uint64_t( after.rows.at( "progress" ) - before.rows.at( "progress" ) ), r.progress_rows ) << where;
         EXPECT_LE( after.logs.size(), before.logs.size() + 1 ) << where;
         EXPECT_EQ( after.rows.at( "benchlog_logs" ), static_cast< long long >( after.logs.size() ) ) << where;
      }
      else {
         ASSERT_EQ( r.outcome, benchlog::storage::log_outcome::rejected ) << where;
         ++rejected;
         ASSERT_NE( r.first_error(), nullptr ) << where << ": rejected without an error diagnostic";
         ASSERT_TRUE( after == before ) << where << ": a rejected log left a trace";
         // The merge may refuse more than the validator (values SQLite cannot store), never less.
         if( reference.report.valid() && ++valid_but_rejected <= 3 ) {
            std::cout << "[ damaged  ] " << where << ": valid for the validator, refused by the merge: " << r.first_error()->message.substr( 0, 300 ) << "\n";
         }
      }
      if( round % 500 == 499 ) {
         ASSERT_EQ( integrity( c.get() ), "ok" ) << "after " << where;
      }
      if( ::testing::Test::HasFailure() ) {
         break;
      }
   }
   db.update_views();
   EXPECT_EQ( integrity( c.get() ), "ok" );
   EXPECT_GT( merged, 0u );
   EXPECT_GT( rejected, std::size_t( rounds / 4 ) );
   std::cout << "[ damaged  ] " << rounds << " damaged logs merged in process: " << merged << " merged, " << rejected << " rejected (" << valid_but_rejected
             << " of them valid for the validator); database " << fs::file_size( db_path ) << " bytes\n";
}
