// Differential test against Debian's /usr/bin/ompl_benchmark_statistics (ompl-demos):
// it reads every valid fixture we do not warn about, with the runs we count, and it
// fails (or hangs) on exactly the fixtures whose warnings say it will (spec/errors.md,
// impact "reference"): W401, W403, W404, W415 (without --moveit), W416, W422, and
// W402 on the last block; and it hangs on a missing "|>>>" (E104).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sqlite3.h>

#include "benchlog/document.hpp"
#include "format_support.hpp"

namespace benchlog::test {
namespace {

const fs::path reference = "/usr/bin/ompl_benchmark_statistics";

long long count_rows( const fs::path& db, const char* table )
{
   sqlite3* handle = nullptr;
   long long n = -1;
   if( sqlite3_open_v2( db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr ) == SQLITE_OK ) {
      sqlite3_stmt* stmt = nullptr;
      const std::string sql = std::string( "SELECT COUNT(*) FROM " ) + table;
      if( sqlite3_prepare_v2( handle, sql.c_str(), -1, &stmt, nullptr ) == SQLITE_OK && sqlite3_step( stmt ) == SQLITE_ROW ) {
         n = sqlite3_column_int64( stmt, 0 );
      }
      sqlite3_finalize( stmt );
   }
   sqlite3_close( handle );
   return n;
}

enum class verdict { reads, fails, hangs };

const char* name_of( verdict v )
{
   return v == verdict::reads ? "reads it" : ( v == verdict::fails ? "fails" : "hangs" );
}

// What our diagnostics predict the reference does with a log.
verdict predicted( const read_result& read )
{
   static const std::set< code > fatal = { code::no_trailing_separator, code::untyped_experiment_property, code::unsafe_property_name, code::moveit_legacy_dialect, code::unreadable_by_reference, code::untyped_run_property };
   const auto& pre = read.doc.pre;
   const auto* last_block = pre.cpuinfo ? &*pre.cpuinfo : ( pre.setup ? &*pre.setup : nullptr );
   verdict v = verdict::reads;
   for( const auto& d : read.report.diagnostics ) {
      if( d.id == code::setup_without_newline && last_block && d.pos.line == last_block->pos.line ) {
         return verdict::hangs;   // it reads to the end of the file and on, forever
      }
      if( fatal.count( d.id ) ) {
         v = verdict::fails;
      }
   }
   return v;
}

struct job {
   fs::path log;
   bool moveit = false;
   fs::path db;
   verdict expected = verdict::reads;
   std::size_t runs = 0;
   std::size_t planners = 0;
   int status = -1;
};

// Runs the reference on the jobs through reference_reader.py (one interpreter,
// a forked reader per log): 60 s at most for each, 3 s for those expected to hang.
void run_reference( std::vector< job >& jobs, const temp_dir& dir )
{
   if( jobs.empty() ) {
      return;
   }
   const fs::path input = dir / "jobs.txt";
   std::string lines;
   for( const auto& j : jobs ) {
      lines += std::string( j.moveit ? "1" : "0" ) + ( j.expected == verdict::hangs ? "\t3\t" : "\t60\t" ) + j.db.string() + "\t" + j.log.string() + "\n";
   }
   spit( input, lines );
   const fs::path driver = source_dir() / "tests" / "format" / "reference_reader.py";
   const auto r = run_shell( "/usr/bin/python3 " + shell_quote( driver.string() ) + " " + shell_quote( reference.string() ), { input } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   std::istringstream out( r.out );
   std::size_t k = 0;
   for( std::string line; std::getline( out, line ) && k < jobs.size(); ++k ) {
      const std::size_t tab = line.find( '\t' );
      EXPECT_EQ( line.substr( tab + 1 ), jobs[ k ].log.string() );
      jobs[ k ].status = std::stoi( line.substr( 0, tab ) );
   }
   EXPECT_EQ( k, jobs.size() ) << r.out << r.err;
}

TEST( reference_reader, agrees_with_the_warnings_on_every_valid_fixture )
{
   if( !fs::exists( reference ) || !fs::exists( "/usr/bin/python3" ) ) {
      GTEST_SKIP() << reference << " is not installed (Debian package ompl-demos)";
   }
   temp_dir dir( "reference" );
   std::vector< fs::path > logs = valid_fixtures();
   for( auto& l : strict_fixtures() ) {
      logs.push_back( l );
   }
   std::vector< job > jobs;
   jobs.reserve( 2 * logs.size() );
   for( const auto& log : logs ) {
      const read_result read = read_file( log.string() );
      ASSERT_TRUE( read.parsed ) << label( log );
      job j;
      j.log = log;
      j.db = dir / ( log.stem().string() + ".db" );
      j.expected = predicted( read );
      j.runs = read.report.runs;
      j.planners = read.report.planners;
      jobs.push_back( j );
      // A legacy log it reads with --moveit.
      if( std::any_of( read.report.diagnostics.begin(), read.report.diagnostics.end(), []( const diagnostic& d ) { return d.id == code::moveit_legacy_dialect; } ) ) {
         j.moveit = true;
         j.db = dir / ( log.stem().string() + "-moveit.db" );
         j.expected = verdict::reads;
         jobs.push_back( j );
      }
   }
   // And the reference loops forever on a missing "|>>>", which benchlog reports (E104).
   job unclosed;
   unclosed.log = fixtures_dir() / "invalid" / "missing-block-end.log";
   unclosed.db = dir / "missing-block-end.db";
   unclosed.expected = verdict::hangs;
   jobs.push_back( unclosed );
   run_reference( jobs, dir );
   std::size_t read_count = 0;
   std::size_t failed_count = 0;
   for( const auto& j : jobs ) {
      SCOPED_TRACE( label( j.log ) + ( j.moveit ? " --moveit" : "" ) );
      const verdict actual = j.status == 0 ? verdict::reads : ( j.status == 124 ? verdict::hangs : verdict::fails );
      EXPECT_EQ( name_of( actual ), std::string( name_of( j.expected ) ) ) << "status " << j.status << "; benchlog says:\n" << joined( positions_and_codes( validate_file( j.log.string() ) ) );
      if( actual == verdict::reads && j.expected == verdict::reads ) {
         ++read_count;
         // It stores the runs we count, one experiment, at most one configuration per planner.
         EXPECT_EQ( count_rows( j.db, "runs" ), static_cast< long long >( j.runs ) );
         EXPECT_EQ( count_rows( j.db, "experiments" ), 1 );
         EXPECT_LE( count_rows( j.db, "plannerConfigs" ), static_cast< long long >( j.planners ) );
      }
      failed_count += j.expected == verdict::fails ? 1 : 0;
   }
   EXPECT_GE( read_count, 20u );
   EXPECT_GE( failed_count, 6u );
}

}  // namespace
}  // namespace benchlog::test
