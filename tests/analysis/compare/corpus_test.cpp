// benchlog compare on the public corpus merged into one database: 8 experiments
// named "Benchmark" (time limits 0.01, 2 and 4 s, several hosts) are kept apart
// unless --pool, each run is censored at its own experiment's time limit (checked
// against R's survival package with per-run censoring), and the text output of
// every comparison here fits 100 columns.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

#include "support.hpp"

namespace fs = std::filesystem;
using namespace benchlog::test;

namespace {

fs::path merged_corpus( const temp_dir& dir )
{
   const fs::path db = dir / "corpus.db";
   std::string logs;
   for( const auto& log : files_in( shared_dir() / "corpus" / "public", ".log" ) ) {
      logs += ' ' + shell_quote( log );
   }
   EXPECT_EQ( benchlog_command( "merge -q -d " + shell_quote( db ) + logs ).status, 0 );
   return db;
}

// The runs of a planner in the experiments named `name`: (time, solved) with an
// unsolved run censored at its own experiment's time limit, as R gets them.
std::pair< std::string, std::string > censored_runs( const fs::path& db, const std::string& name, const std::string& planner )
{
   sqlite3* c = nullptr;
   sqlite3_open_v2( db.c_str(), &c, SQLITE_OPEN_READONLY, nullptr );
   sqlite3_stmt* s = nullptr;
   sqlite3_prepare_v2( c,
                       "SELECT r.time, r.solved, e.timelimit FROM runs r JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid "
                       "WHERE e.name = ? AND p.name = ? ORDER BY r.id",
                       -1, &s, nullptr );
   sqlite3_bind_text( s, 1, name.c_str(), -1, SQLITE_TRANSIENT );
   sqlite3_bind_text( s, 2, planner.c_str(), -1, SQLITE_TRANSIENT );
   std::vector< double > times;
   std::vector< double > events;
   while( sqlite3_step( s ) == SQLITE_ROW ) {
      const bool solved = sqlite3_column_int( s, 1 ) == 1;
      if( solved && sqlite3_column_type( s, 0 ) == SQLITE_NULL ) {
         continue;
      }
      times.push_back( solved ? sqlite3_column_double( s, 0 ) : sqlite3_column_double( s, 2 ) );
      events.push_back( solved ? 1 : 0 );
   }
   sqlite3_finalize( s );
   sqlite3_close( c );
   return { numbers( times ), numbers( events ) };
}

}  // namespace

TEST( compare_corpus, experiments_that_share_a_name_are_kept_apart_unless_pooled )
{
   if( !have_shared_corpus() ) {
      GTEST_SKIP() << "no shared corpus";
   }
   temp_dir dir;
   const fs::path db = merged_corpus( dir );
   const auto apart = benchlog_command( "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners geometric_RRTstar,CustomOpt --experiment Benchmark --format json" );
   ASSERT_EQ( apart.status, 0 ) << apart.out << apart.err;
   const auto j = nlohmann::json::parse( apart.out );
   std::set< double > limits;
   std::set< std::string > names;
   for( const auto& g : j[ "groups" ] ) {
      limits.insert( g[ "time_limit" ].get< double >() );
      names.insert( g[ "experiment" ].get< std::string >() );
      for( const auto& a : g[ "attributes" ] ) {
         for( const auto& n : a[ "notes" ] ) {
            EXPECT_EQ( n.get< std::string >().find( "time limits differ" ), std::string::npos ) << g[ "experiment" ];
         }
      }
   }
   // RRTstar and CustomOpt ran in 4 experiments: 4 s on two hosts, 2 s on one of them.
   EXPECT_EQ( limits, ( std::set< double >{ 2, 4 } ) ) << apart.out;
   EXPECT_EQ( names, ( std::set< std::string >{ "Benchmark (timelimit 2 s, host 0800db45dfe9)", "Benchmark (timelimit 4 s, host 0800db45dfe9)", "Benchmark (timelimit 4 s, host a1bb3846c093)" } ) )
      << apart.out;
   // --pool: one group, said so, and the time limits say how the runs were censored.
   const auto pooled = benchlog_command( "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners RRTstar,CustomOpt --experiment Benchmark --pool" );
   ASSERT_EQ( pooled.status, 0 ) << pooled.out << pooled.err;
   EXPECT_NE( pooled.out.find( "pooled (--pool)" ), std::string::npos ) << pooled.out;
   EXPECT_NE( pooled.out.find( "each run is censored at its own experiment's limit" ), std::string::npos ) << pooled.out;
   // The report keeps them apart too.
   const auto report = benchlog_command( "report " + shell_quote( db ) + " --experiment Benchmark -o -" );
   ASSERT_EQ( report.status, 0 ) << report.err;
   EXPECT_NE( report.out.find( "data-experiment=\"Benchmark (timelimit 0.01 s, host francesco)\"" ), std::string::npos );
   EXPECT_EQ( report.out.find( "data-experiment=\"Benchmark\"" ), std::string::npos );
   const auto report_pooled = benchlog_command( "report " + shell_quote( db ) + " --experiment Benchmark --pool -o -" );
   EXPECT_NE( report_pooled.out.find( "data-experiment=\"Benchmark\"" ), std::string::npos );
   EXPECT_NE( report_pooled.out.find( "pooled (--pool) across timelimit" ), std::string::npos );
}

TEST( compare_corpus, each_run_is_censored_at_its_own_time_limit_as_r_survival )
{
   if( !have_shared_corpus() ) {
      GTEST_SKIP() << "no shared corpus";
   }
   if( run_shell( "Rscript -e 'library(survival)' >/dev/null 2>&1" ).status != 0 ) {
      GTEST_SKIP() << "R with the survival package is not installed";
   }
   temp_dir dir;
   const fs::path db = merged_corpus( dir );
   // Pooled on purpose: "Benchmarking for Car" ran with time limits of 20, 25 and 50 s,
   // and some runs of each did not solve: one log-rank test over runs censored at 20,
   // 25 and 50 s.
   const auto o = benchlog_command( "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners control_RRT,KPIECE1 --experiment 'Benchmarking for Car' --pool --attribute time --format json --min-runs 5" );
   ASSERT_EQ( o.status, 1 ) << o.out << o.err;   // KPIECE1 is much slower: a regression
   const auto j = nlohmann::json::parse( o.out );
   ASSERT_EQ( j[ "groups" ].size(), 1u ) << o.out;
   const auto& time = j[ "groups" ][ 0 ][ "attributes" ][ 0 ];
   ASSERT_EQ( time[ "attribute" ], "time" );
   const auto [ t1, e1 ] = censored_runs( db, "Benchmarking for Car", "control_RRT" );
   const auto [ t2, e2 ] = censored_runs( db, "Benchmarking for Car", "control_KPIECE1" );
   for( const char* limit : { "20,", "25,", "50," } ) {
      EXPECT_NE( ( ',' + t2 + ',' ).find( std::string( "," ) + limit ), std::string::npos ) << "KPIECE1 runs censored at " << limit << " s: " << t2;
   }
   std::ofstream( dir / "cases.txt" ) << "1\tlogrank\t" << t1 << '\t' << e1 << '\t' << t2 << '\t' << e2 << "\n2\tkm\t" << t1 << '\t' << e1 << "\n3\tkm\t" << t2 << '\t' << e2 << '\n';
   ASSERT_EQ( run_shell( "Rscript " + shell_quote( fs::path( BENCHLOG_COMPARE_TEST_DIR ) / "r_reference.R" ) + ' ' + shell_quote( dir / "cases.txt" ) + ' ' + shell_quote( dir / "r.txt" ) ).status, 0 );
   const auto r = read_results( dir / "r.txt" );
   EXPECT_NEAR( time[ "p" ].get< double >(), r.at( 1 )[ 1 ], 1e-9 * std::max( 1.0, r.at( 1 )[ 1 ] ) );
   const auto same = []( const nlohmann::json& v, double x ) { return v.is_null() ? std::isnan( x ) : std::abs( v.get< double >() - x ) <= 1e-12 * std::max( 1.0, std::abs( x ) ); };
   EXPECT_TRUE( same( time[ "baseline" ], r.at( 2 )[ 0 ] ) ) << time[ "baseline" ] << " vs R " << r.at( 2 )[ 0 ];
   EXPECT_TRUE( same( time[ "candidate" ], r.at( 3 )[ 0 ] ) ) << time[ "candidate" ] << " vs R " << r.at( 3 )[ 0 ];
   EXPECT_EQ( time[ "n_baseline" ].get< std::size_t >(), static_cast< std::size_t >( std::count( t1.begin(), t1.end(), ',' ) + 1 ) );
}

TEST( compare_corpus, every_text_comparison_fits_100_columns )
{
   if( !have_shared_corpus() ) {
      GTEST_SKIP() << "no shared corpus";
   }
   temp_dir dir;
   const fs::path db = merged_corpus( dir );
   const fs::path logs = shared_dir() / "corpus" / "public";
   std::vector< std::string > calls = {
      "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners RRTConnect,RRT",
      "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners RRTConnect,RRT --attribute all --runs-needed",
      "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners RRTConnect,RRT --pool --attribute all",
      "compare " + shell_quote( db ) + ' ' + shell_quote( db ) + " --planners PRM,RRTstar --attribute all",
   };
   // Every pair of the corpus's logs of one project, one after the other.
   std::vector< fs::path > all = files_in( logs, ".log" );
   for( std::size_t i = 0; i + 1 < all.size(); ++i ) {
      const std::string a = all[ i ].filename().string();
      const std::string b = all[ i + 1 ].filename().string();
      if( a.substr( 0, a.find( "__" ) ) == b.substr( 0, b.find( "__" ) ) ) {
         calls.push_back( "compare " + shell_quote( all[ i ] ) + ' ' + shell_quote( all[ i + 1 ] ) + " --attribute all" );
      }
   }
   std::size_t tables = 0;
   for( const auto& call : calls ) {
      const auto o = benchlog_command( call );
      EXPECT_LE( o.status, 1 ) << call << '\n' << o.err;
      EXPECT_LE( widest_line( o.out ), 100u ) << call << '\n' << o.out;
      tables += o.out.find( "  attribute " ) != std::string::npos ? 1 : 0;
   }
   EXPECT_GE( tables, 6u );   // the calls compare something
}
