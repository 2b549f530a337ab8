// The inputs the fuzzers once crashed on (fuzz/regressions/*), replayed through the
// ordinary build with the fuzzers' properties: the parser and validator, the JSON
// reader (with its round trip and the conversion to a log), and the storage writer
// into an in-memory database (no failure, integrity_check ok, whole or nothing).
// Every input goes through all three, whichever fuzzer found it.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "benchlog/writer.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

std::vector< fs::path > regressions()
{
   std::vector< fs::path > out;
   std::error_code ec;
   for( const auto& e : fs::directory_iterator( benchlog::test::source_dir() / "fuzz" / "regressions", ec ) ) {
      if( e.is_regular_file() && e.path().filename().string().front() != '.' && e.path().extension() != ".md" ) {
         out.push_back( e.path() );
      }
   }
   std::sort( out.begin(), out.end() );
   return out;
}

long long count( sqlite3* db, const char* sql )
{
   sqlite3_stmt* st = nullptr;
   long long n = -1;
   if( sqlite3_prepare_v2( db, sql, -1, &st, nullptr ) == SQLITE_OK && sqlite3_step( st ) == SQLITE_ROW ) {
      n = sqlite3_column_int64( st, 0 );
   }
   sqlite3_finalize( st );
   return n;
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

}  // namespace

TEST( fuzz_regressions, replay_through_parser_json_and_storage )
{
   const auto inputs = regressions();
   ASSERT_FALSE( inputs.empty() ) << "fuzz/regressions is empty";
   for( const auto& path : inputs ) {
      SCOPED_TRACE( path.filename().string() );
      const std::string bytes = slurp( path );

      // fuzz_parse: an accepted log written by the writer reads back to the same text.
      const benchlog::read_result log = benchlog::read_string( bytes, path.string() );
      if( !log.report.valid() ) {
         EXPECT_NE( log.report.first_error(), nullptr );
      }
      if( log.parsed ) {
         const std::string written = benchlog::to_log_string( log.doc );
         const benchlog::read_result again = benchlog::read_string( written, "rewritten.log" );
         ASSERT_TRUE( again.parsed );
         EXPECT_EQ( benchlog::to_log_string( again.doc ), written );
      }

      // fuzz_json: an accepted document round-trips; its log text converts.
      const benchlog::json::read_result json = benchlog::json::read_document( bytes, path.string() );
      if( json.ok() ) {
         const std::string written = benchlog::json::to_json_string( json.doc );
         const benchlog::json::read_result again = benchlog::json::read_document( written, "rewritten.json" );
         ASSERT_TRUE( again.ok() );
         EXPECT_EQ( benchlog::json::to_json_string( again.doc ), written );
         (void)benchlog::to_log_string( again.doc );
      }

      // fuzz_sqlite: merged whole or not at all into an in-memory database.
      benchlog::sqlite::connection c( ":memory:" );
      benchlog::sqlite::backend db( c );
      benchlog::storage::merge_options options;
      options.jobs = 1;
      const auto summary = benchlog::storage::merge_logs( db, { path.string() }, options );
      ASSERT_FALSE( summary.database_failed ) << summary.database_error;
      ASSERT_EQ( summary.logs.size(), 1u );
      EXPECT_EQ( integrity( c.get() ), "ok" );
      const auto& r = summary.logs.front();
      if( r.outcome == benchlog::storage::log_outcome::merged ) {
         EXPECT_EQ( count( c.get(), "SELECT count(*) FROM experiments" ), 1 );
         EXPECT_EQ( count( c.get(), "SELECT count(*) FROM runs" ), static_cast< long long >( r.runs ) );
      }
      else {
         EXPECT_LE( count( c.get(), "SELECT count(*) FROM experiments" ), 0 ) << "a rejected log left a trace";
         EXPECT_LE( count( c.get(), "SELECT count(*) FROM runs" ), 0 ) << "a rejected log left a trace";
      }
   }
   std::cout << "[ fuzz     ] " << inputs.size() << " regression inputs replayed\n";
}
