// Testing the tester: under the null the false-alarm rate is alpha, a 60 % slowdown
// with 100 runs a side is found, and the power the method predicts is the power it has.
#include <gtest/gtest.h>

#include <ctime>

#include "benchlog/compare.hpp"
#include "benchlog/compare/power.hpp"
#include "benchlog/compare/survival.hpp"
#include "support.hpp"

namespace bc = benchlog::compare;
using namespace benchlog::test;

namespace {

// Two versions of `groups` experiments in one database: candidate times x factor.
bc::result compare_versions( const temp_dir& dir, std::size_t groups, std::size_t runs, double factor, std::uint64_t seed, bc::options o )
{
   std::mt19937_64 rng( seed );
   std::vector< synthetic_experiment > experiments;
   for( std::size_t g = 0; g < groups; ++g ) {
      const std::string name = "problem" + std::to_string( g );
      experiments.push_back( { name, "A", "geometric_RRTConnect", 5, lognormal_runs( rng, runs, 0.6, 1.0, 5 ) } );
      experiments.push_back( { name, "B", "geometric_RRTConnect", 5, lognormal_runs( rng, runs, 0.6, factor, 5 ) } );
   }
   const auto db = dir / ( "versions" + std::to_string( seed ) + ".db" );
   write_database( db, experiments );
   bc::input baseline{ db.string(), { { { "version", "A" } } }, "A" };
   bc::input candidate{ db.string(), { { { "version", "B" } } }, "B" };
   return bc::compare( baseline, candidate, o );
}

const bc::attribute_comparison& row( const bc::group_comparison& g, const std::string& attribute )
{
   for( const auto& a : g.attributes ) {
      if( a.attribute == attribute ) {
         return a;
      }
   }
   throw std::runtime_error( "no row " + attribute );
}

}  // namespace

TEST( compare_calibration, false_alarms_under_the_null_are_alpha )
{
   // 500 comparisons of two samples of one distribution (lognormal times, some
   // censored at the limit). Binomial(500, 0.05): 99 % of counts lie in [15, 36].
   temp_dir dir;
   bc::options o;
   o.adjust = bc::correction::none;
   const bc::result r = compare_versions( dir, 500, 30, 1.0, 1, o );
   ASSERT_EQ( r.groups.size(), 500u );
   std::size_t time_alarms = 0;
   std::size_t length_alarms = 0;
   std::size_t solved_alarms = 0;
   std::size_t regressions = 0;
   for( const auto& g : r.groups ) {
      time_alarms += row( g, "time" ).p < 0.05 ? 1 : 0;
      length_alarms += row( g, "solution_length" ).p < 0.05 ? 1 : 0;
      solved_alarms += row( g, "solved" ).p < 0.05 ? 1 : 0;
      bool any = false;
      for( const auto& a : g.attributes ) {
         any = any || a.outcome == bc::verdict::regression;
      }
      regressions += any ? 1 : 0;
   }
   std::printf( "false alarms in 500 null comparisons at alpha 0.05: log-rank %zu, Mann-Whitney %zu, Fisher %zu; groups with a regression verdict %zu\n", time_alarms, length_alarms, solved_alarms,
                regressions );
   EXPECT_GE( time_alarms, 15u );
   EXPECT_LE( time_alarms, 36u );
   EXPECT_GE( length_alarms, 15u );
   EXPECT_LE( length_alarms, 36u );
   EXPECT_LE( solved_alarms, 36u );   // Fisher's test is conservative: fewer is right
   // A regression needs the bad direction and the threshold too: at most about
   // alpha of the null comparisons (three tests per group, uncorrected) fail.
   EXPECT_LE( regressions, 50u );
}

TEST( compare_calibration, a_60_percent_slowdown_with_100_runs_is_found )
{
   // One call per seed, as CI runs it: Holm over that call's tests.
   temp_dir dir;
   std::size_t found = 0;
   std::size_t calls_failing = 0;
   for( std::uint64_t seed = 0; seed < 200; ++seed ) {
      const bc::result r = compare_versions( dir, 1, 100, 1.6, 1000 + seed, bc::options{} );
      found += row( r.groups.at( 0 ), "time" ).outcome == bc::verdict::regression ? 1 : 0;
      calls_failing += r.regression() ? 1 : 0;
   }
   std::printf( "60%% slowdown, 100 runs a side, lognormal sdlog 0.6: time regression found in %zu of 200 seeds\n", found );
   EXPECT_GE( found, 190u );   // >= 95 %
   EXPECT_EQ( calls_failing, found );
}

TEST( compare_calibration, two_samples_of_one_distribution_exit_0_in_about_95_percent_of_seeds )
{
   temp_dir dir;
   std::size_t passing = 0;
   for( std::uint64_t seed = 0; seed < 200; ++seed ) {
      passing += compare_versions( dir, 1, 50, 1.0, 5000 + seed, bc::options{} ).regression() ? 0 : 1;
   }
   std::printf( "two samples of one distribution, 50 runs a side: no regression in %zu of 200 seeds\n", passing );
   // Holm over the call's tests keeps the family-wise false alarms at or below alpha
   // (below: a false alarm must also be in the bad direction and beyond the threshold).
   EXPECT_GE( passing, 184u );   // Binomial(200, 0.95): 99 % above 183
}

TEST( compare_calibration, measured_power_matches_predicted_power )
{
   // A 15 % slowdown with 100 runs a side: neither certain nor hopeless.
   std::mt19937_64 rng( 3 );
   const std::size_t seeds = 400;
   double predicted = 0;
   std::size_t detected = 0;
   for( std::size_t s = 0; s < seeds; ++s ) {
      const auto b = lognormal_runs( rng, 100, 0.6, 1.0, 5 );
      const auto c = lognormal_runs( rng, 100, 0.6, 1.15, 5 );
      std::vector< bc::timed_run > reference;
      std::vector< bc::observation > ob;
      std::vector< bc::observation > oc;
      for( const auto& r : b ) {
         reference.push_back( { r.time, r.solved, 5 } );
         ob.push_back( { r.time, r.solved } );
      }
      for( const auto& r : c ) {
         oc.push_back( { r.time, r.solved } );
      }
      predicted += bc::power_from_noncentrality( bc::logrank_noncentrality( reference, 1.15, 100, 100 ), 0.05 );
      detected += bc::logrank( ob, oc ).p < 0.05 ? 1 : 0;
   }
   predicted /= seeds;
   const double measured = static_cast< double >( detected ) / seeds;
   std::printf( "15%% slowdown, 100 runs a side: measured power %.3f, predicted %.3f (%zu seeds)\n", measured, predicted, seeds );
   // Three binomial standard errors (about 0.07 here) plus 0.03 for the plug-in.
   EXPECT_NEAR( measured, predicted, 3 * std::sqrt( predicted * ( 1 - predicted ) / seeds ) + 0.03 );
   EXPECT_GT( measured, 0.2 );
   EXPECT_LT( measured, 0.9 );
}

TEST( compare_calibration, nothing_significant_says_what_could_have_been_seen )
{
   temp_dir dir;
   const bc::result r = compare_versions( dir, 1, 12, 1.0, 4, bc::options{} );
   const auto& t = row( r.groups.at( 0 ), "time" );
   EXPECT_EQ( t.outcome, bc::verdict::no_change );
   EXPECT_GT( t.minimum_detectable, 0.2 );   // 12 runs cannot see a 20 % change at sdlog 0.6
   ASSERT_EQ( t.needed.size(), 3u );
   EXPECT_GT( t.needed[ 0 ].runs, t.needed[ 1 ].runs );
   EXPECT_GT( t.needed[ 1 ].runs, t.needed[ 2 ].runs );
   // About 16 (z 2.8)^2 / log(1.1)^2 * (0.6)^2 / efficiency: hundreds of runs for 10 %.
   EXPECT_GT( t.needed[ 0 ].runs, 200u );
   const bc::result few = compare_versions( dir, 1, 9, 3.0, 5, bc::options{} );
   EXPECT_EQ( row( few.groups.at( 0 ), "time" ).outcome, bc::verdict::not_enough_runs );
   EXPECT_FALSE( few.regression() );
}

TEST( compare_speed, two_100000_run_databases_in_under_a_second )
{
   temp_dir dir;
   std::mt19937_64 rng( 6 );
   std::vector< synthetic_experiment > base;
   std::vector< synthetic_experiment > cand;
   for( const char* planner : { "geometric_RRTConnect", "geometric_RRT", "geometric_KPIECE1", "geometric_PRM" } ) {
      base.push_back( { "maze", "A", planner, 5, lognormal_runs( rng, 25000, 0.6, 1.0, 5 ) } );
      cand.push_back( { "maze", "B", planner, 5, lognormal_runs( rng, 25000, 0.6, 1.02, 5 ) } );
   }
   write_database( dir / "a.db", base );
   write_database( dir / "b.db", cand );
   const std::clock_t start = std::clock();
   const bc::result r = bc::compare( { ( dir / "a.db" ).string(), {}, "a" }, { ( dir / "b.db" ).string(), {}, "b" } );
   const double seconds = static_cast< double >( std::clock() - start ) / CLOCKS_PER_SEC;
   std::printf( "compare two 100,000-run databases (4 planners, 3 attributes): %.3f s CPU\n", seconds );
   EXPECT_EQ( r.groups.size(), 4u );
   if( !under_address_sanitizer ) {
      EXPECT_LT( seconds, 1.0 );
   }
}

TEST( compare_speed, two_20000_run_planners_with_ties_in_under_2_seconds )
{
   // Rounded values: most of the 4e8 differences of Hodges-Lehmann are tied, which the
   // bisection it replaced had to list (quadratic: 26.9 s for 4,000 runs a side).
   temp_dir dir;
   std::mt19937_64 rng( 8 );
   auto rounded = [ & ]( double factor ) {
      auto runs = lognormal_runs( rng, 20000, 0.6, factor, 5 );
      for( auto& r : runs ) {
         r.time = std::round( r.time * 100 ) / 100;
         r.length = std::round( r.length * 2 ) / 2;
      }
      return runs;
   };
   write_database( dir / "a.db", { { "maze", "A", "geometric_RRTConnect", 5, rounded( 1.0 ) } } );
   write_database( dir / "b.db", { { "maze", "B", "geometric_RRTConnect", 5, rounded( 1.02 ) } } );
   const std::clock_t start = std::clock();
   const bc::result r = bc::compare( { ( dir / "a.db" ).string(), {}, "a" }, { ( dir / "b.db" ).string(), {}, "b" } );
   const double seconds = static_cast< double >( std::clock() - start ) / CLOCKS_PER_SEC;
   std::printf( "compare two 20,000-run planners with ties: %.3f s CPU\n", seconds );
   ASSERT_EQ( r.groups.size(), 1u );
   EXPECT_EQ( r.tests, 3u );
   if( !under_address_sanitizer ) {
      EXPECT_LT( seconds, 2.0 );
   }
}
