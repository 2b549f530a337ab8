// `benchlog compare` as a user runs it: exit codes, the three formats (JSON checked
// against spec/compare.schema.json), selections on one database, and real logs of
// benchlog-produce (a planner setting that matters, and two seeds that do not).
#include <gtest/gtest.h>

#include <fstream>

#include "support.hpp"

namespace fs = std::filesystem;
using namespace benchlog::test;

namespace {

process_result compare( const std::string& arguments )
{
   const process_result o = benchlog_command( "compare " + arguments );
   // Every text comparison of these tests fits 100 columns (--wide is the full table).
   if( arguments.find( "--format" ) == std::string::npos && arguments.find( "--wide" ) == std::string::npos && arguments.find( "--help" ) == std::string::npos ) {
      EXPECT_LE( widest_line( o.out ), 100u ) << o.out;
   }
   return o;
}

// A database with versions A and B of one problem; B's times x factor.
fs::path versions( const temp_dir& dir, double factor, std::size_t runs = 60 )
{
   std::mt19937_64 rng( 11 );
   // RRTConnect ran on a maze with one obstacle, RRT on one without: two experiments
   // named "maze", kept apart as "maze (num_obstacles 1)" and "maze (num_obstacles 0)".
   std::vector< synthetic_experiment > e{ { "maze", "OMPL 1.5.2", "geometric_RRTConnect", 5, lognormal_runs( rng, runs, 0.6, 1.0, 5 ), 1 },
                                          { "maze", "OMPL 1.6.0", "geometric_RRTConnect", 5, lognormal_runs( rng, runs, 0.6, factor, 5 ), 1 },
                                          { "maze", "OMPL 1.5.2", "geometric_RRT", 5, lognormal_runs( rng, runs, 0.6, 1.0, 5 ), 0 },
                                          { "maze", "OMPL 1.6.0", "geometric_RRT", 5, lognormal_runs( rng, runs, 0.6, 1.0, 5 ), 0 } };
   const fs::path db = dir / ( "versions" + std::to_string( factor ) + ".db" );
   write_database( db, e );
   return db;
}

bool validate( const fs::path& json )
{
   const int rc = run_shell( "/usr/bin/python3 " + shell_quote( source_dir() / "tests" / "formats" / "validate_schema.py" ) + ' ' + shell_quote( source_dir() / "spec" / "compare.schema.json" ) + ' ' + shell_quote( json ) ).status;
   if( rc == 77 ) {
      return true;
   }
   return rc == 0;
}

}  // namespace

TEST( compare_command, a_slowdown_is_a_regression_with_planner_attribute_effect_and_interval )
{
   temp_dir dir;
   const auto db = versions( dir, 1.6 );
   const auto o = compare( shell_quote( db ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0'" );
   EXPECT_EQ( o.status, 1 ) << o.out << o.err;
   EXPECT_NE( o.out.find( "REGRESSION" ), std::string::npos ) << o.out;
   EXPECT_NE( o.out.find( "regression: maze (num_obstacles 1) / RRTConnect: time" ), std::string::npos ) << o.out;
   const auto wide = compare( shell_quote( db ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0' --wide" );
   EXPECT_NE( wide.out.find( "HR " ), std::string::npos ) << wide.out;
   EXPECT_EQ( o.out.find( "\x1b[" ), std::string::npos );   // no colour into a file
   const auto md = compare( shell_quote( db ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0' --format markdown --runs-needed" );
   EXPECT_EQ( md.status, 1 );
   EXPECT_NE( md.out.find( "| attribute | n |" ), std::string::npos ) << md.out;
   EXPECT_NE( md.out.find( "**REGRESSION**" ), std::string::npos ) << md.out;
   EXPECT_NE( md.out.find( "runs a side" ), std::string::npos ) << md.out;
   const auto js = compare( shell_quote( db ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0' --format json" );
   EXPECT_EQ( js.status, 1 );
   std::ofstream( dir / "r.json" ) << js.out;
   EXPECT_TRUE( validate( dir / "r.json" ) ) << js.out;
   EXPECT_NE( js.out.find( "\"verdict\": \"regression\"" ), std::string::npos );
}

TEST( compare_command, no_difference_exits_0_and_thresholds_apply )
{
   temp_dir dir;
   const auto db = versions( dir, 1.0 );
   const auto o = compare( shell_quote( db ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0' --format json" );
   EXPECT_EQ( o.status, 0 ) << o.out << o.err;
   std::ofstream( dir / "r.json" ) << o.out;
   EXPECT_TRUE( validate( dir / "r.json" ) );
   // A slowdown below a generous threshold is not a regression.
   const auto slow = versions( dir, 1.6 );
   EXPECT_EQ( compare( shell_quote( slow ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0' --threshold time=200%" ).status, 0 );
   // Two planners of one database.
   const auto p = compare( shell_quote( slow ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.5.2' --planners RRTConnect,RRT" );
   EXPECT_EQ( p.status, 0 ) << p.out << p.err;
   EXPECT_NE( p.out.find( "maze / RRTConnect -> RRT" ), std::string::npos ) << p.out;
}

TEST( compare_command, usage_and_input_errors )
{
   temp_dir dir;
   const auto db = versions( dir, 1.0 );
   EXPECT_EQ( compare( shell_quote( db ) ).status, 2 );
   EXPECT_EQ( compare( "a b c" ).status, 2 );
   EXPECT_EQ( compare( shell_quote( db ) + " --baseline novalue --candidate x=y" ).status, 2 );
   EXPECT_EQ( compare( shell_quote( db ) + " --baseline nosuchcolumn=1 --candidate version=A" ).status, 2 );
   EXPECT_EQ( compare( shell_quote( db ) + " " + shell_quote( db ) + " --threshold time=10" ).status, 2 );
   EXPECT_EQ( compare( shell_quote( db ) + " " + shell_quote( db ) + " --correction sidak" ).status, 2 );
   EXPECT_EQ( compare( shell_quote( db ) + " --planners RRT" ).status, 2 );
   const auto missing = compare( shell_quote( dir / "missing.db" ) + " " + shell_quote( db ) );
   EXPECT_EQ( missing.status, 3 );
   EXPECT_NE( missing.err.find( "missing.db" ), std::string::npos );
   std::ofstream( dir / "bad.log" ) << "this is not a benchmark log\n";
   const auto bad = compare( shell_quote( dir / "bad.log" ) + " " + shell_quote( db ) );
   EXPECT_EQ( bad.status, 1 );   // read, but not a log: invalid input (README, "Commands")
   EXPECT_NE( bad.err.find( "bad.log:" ), std::string::npos ) << bad.err;
   // A value no experiment has is a usage error that lists the values.
   const auto value = compare( shell_quote( db ) + " --baseline version=none --candidate 'version=OMPL 1.6.0'" );
   EXPECT_EQ( value.status, 2 );
   EXPECT_NE( value.err.find( "no experiment has version=none (values of version: OMPL 1.5.2, OMPL 1.6.0)" ), std::string::npos ) << value.err;
   EXPECT_EQ( compare( "--help" ).status, 0 );
   // A typo'd attribute, planner or experiment is a usage error listing what exists.
   const auto attribute = compare( shell_quote( db ) + " " + shell_quote( db ) + " --attribute tme" );
   EXPECT_EQ( attribute.status, 2 );
   EXPECT_NE( attribute.err.find( "no attribute 'tme' (attributes: all, " ), std::string::npos ) << attribute.err;
   EXPECT_NE( attribute.err.find( "solution_length, solved, time)" ), std::string::npos ) << attribute.err;
   const auto planner = compare( shell_quote( db ) + " --planners Foo,RRT" );
   EXPECT_EQ( planner.status, 2 );
   EXPECT_NE( planner.err.find( "no planner 'Foo' (planners: RRT, RRTConnect)" ), std::string::npos ) << planner.err;
   EXPECT_EQ( compare( shell_quote( db ) + " " + shell_quote( db ) + " --experiment mazee" ).status, 2 );
   // The stored name works as well as the short one.
   EXPECT_EQ( compare( shell_quote( db ) + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.5.2' --planners geometric_RRTConnect,geometric_RRT" ).status, 0 );
   // Nothing in common, or nothing that can be tested: never a pass.
   std::mt19937_64 rng( 3 );
   write_database( dir / "other.db", { { "other", "OMPL 1.6.0", "geometric_PRM", 5, lognormal_runs( rng, 30, 0.6, 1.0, 5 ) } } );
   const auto none = compare( shell_quote( db ) + " " + shell_quote( dir / "other.db" ) );
   EXPECT_EQ( none.status, 1 ) << none.out;
   EXPECT_NE( none.err.find( "nothing tested: no experiment and planner in common" ), std::string::npos ) << none.err;
   const auto few = compare( shell_quote( db ) + " " + shell_quote( db ) + " --min-runs 1000 --format json" );
   EXPECT_EQ( few.status, 1 );
   EXPECT_NE( few.out.find( "\"verdict\": \"nothing tested\"" ), std::string::npos ) << few.out;
   std::ofstream( dir / "few.json" ) << few.out;
   EXPECT_TRUE( validate( dir / "few.json" ) ) << few.out;
}

#ifdef BENCHLOG_PRODUCE_EXE
TEST( compare_command, real_logs_of_benchlog_produce )
{
   // RRT with range 0.01 and 0.3 on the maze: the long range solves about ten
   // times faster (2 against 20 ms here). They run one after the other, as a
   // planner sharing the cores with the other and with ctest's other tests was
   // slowed enough to hide a smaller change (range 0.02: 12.3 against 11.7 ms in
   // a CI run). The two seeds run at once, so that a busy machine slows both alike.
   temp_dir dir;
   const std::string produce = shell_quote( BENCHLOG_PRODUCE_EXE );
   const auto log = [ & ]( const std::string& name ) { return shell_quote( dir / name ); };
   ASSERT_EQ( run_shell( "(" + produce + " -p RRT --param RRT.range=0.01 -t 0.5 -n 30 -s 3 -q -o " + log( "short.log" ) + " && " + produce + " -p RRT --param RRT.range=0.3 -t 0.5 -n 30 -s 3 -q -o " +
                         log( "long.log" ) + " && (" + produce + " -p RRTConnect -t 0.5 -n 40 -s 5 -q -o " + log( "seed5.log" ) + " & " + produce + " -p RRTConnect -t 0.5 -n 40 -s 6 -q -o " +
                         log( "seed6.log" ) + " & wait)) 2>/dev/null" ).status,
              0 );
   // Long range as the baseline, short as the candidate: slower, a regression.
   const auto slower = compare( log( "long.log" ) + " " + log( "short.log" ) + " --attribute time --attribute solved" );
   EXPECT_EQ( slower.status, 1 ) << slower.out << slower.err;
   EXPECT_NE( slower.out.find( "planner settings differ: range 0.3 -> 0.01" ), std::string::npos ) << slower.out;
   EXPECT_NE( slower.out.find( "regression: maze / RRT: time" ), std::string::npos ) << slower.out;
   const auto faster = compare( log( "short.log" ) + " " + log( "long.log" ) + " --format json --attribute time" );
   EXPECT_EQ( faster.status, 0 ) << faster.out;
   EXPECT_NE( faster.out.find( "\"verdict\": \"improvement\"" ), std::string::npos ) << faster.out;
   // Same planner, two seeds: no regression (every attribute compared), at a
   // strict alpha and with a practical threshold of 100 % for the wall-clock
   // attributes: two planners running at once on this VM's two cores differ in
   // speed by a quarter and more, each on its core (simplification time 0.20
   // against 0.15 ms, p = 1e-12, in two runs of the same seeds, either way round
   // in CI runs).
   const auto same = compare( log( "seed5.log" ) + " " + log( "seed6.log" ) + " --format json --alpha 0.001 --threshold time=100%,simplification_time=100%" );
   EXPECT_EQ( same.status, 0 ) << same.out << same.err;
   std::ofstream( dir / "same.json" ) << same.out;
   EXPECT_TRUE( validate( dir / "same.json" ) );
   // A planner whose parameters changed is paired by class, and said so; the runs
   // were made one after the other, so wall-clock rows carry a warning (text, JSON).
   ASSERT_EQ( run_shell( produce + " -p RRTConnect:range=0.05 -t 0.5 -n 20 -s 5 -q -o " + log( "ranged.log" ) + " 2>/dev/null" ).status, 0 );
   const auto ranged = compare( log( "seed5.log" ) + " " + log( "ranged.log" ) );
   EXPECT_LE( ranged.status, 1 ) << ranged.err;
   EXPECT_NE( ranged.out.find( "RRTConnect vs RRTConnect[range=0.05]: paired by class" ), std::string::npos ) << ranged.out;
   EXPECT_NE( ranged.out.find( "warning: wall-clock attributes (time) compared across runs made at different times" ), std::string::npos ) << ranged.out;
   const auto ranged_json = compare( log( "seed5.log" ) + " " + log( "ranged.log" ) + " --format json" );
   EXPECT_NE( ranged_json.out.find( "\"warnings\": [\n    \"wall-clock attributes (time)" ), std::string::npos ) << ranged_json.out;
   // By default only solved, time and the solution length attributes are judged.
   EXPECT_EQ( ranged.out.find( "simplification_time" ), std::string::npos ) << ranged.out;
   EXPECT_NE( ranged.out.find( "other attributes not compared (--attribute all" ), std::string::npos ) << ranged.out;
   // The report reads logs too, and draws panels by a planner parameter of a sweep.
   ASSERT_EQ( run_shell( produce + " -p 'RRT:range=0.1|0.3' -t 0.5 -n 10 -s 5 -q -o " + log( "sweep.log" ) + " 2>/dev/null" ).status, 0 );
   const auto page = dir / "sweep.html";
   const auto report = run_shell( shell_quote( benchlog_exe() ) + " report " + log( "sweep.log" ) + " --facet range -o " + shell_quote( page ) + " >/dev/null" ).status;
   EXPECT_EQ( report, 0 );
   const std::string html = slurp( page );
   EXPECT_NE( html.find( "data-facet=\"range\"" ), std::string::npos );
   EXPECT_NE( html.find( "data-value=\"0.3\"" ), std::string::npos );
   // Several logs a side.
   const auto several = compare( log( "seed5.log" ) + " " + log( "long.log" ) + " vs " + log( "seed6.log" ) + " " + log( "short.log" ) + " --attribute time" );
   EXPECT_EQ( several.status, 1 ) << several.out << several.err;
   EXPECT_NE( several.out.find( "maze / RRTConnect" ), std::string::npos );
}
#endif

TEST( compare_command, report_gains_the_comparison_section_and_parameter_panels )
{
   temp_dir dir;
   const auto db = versions( dir, 1.6 );
   const auto html = dir / "r.html";
   const std::string report = "NO_COLOR= " + shell_quote( benchlog_exe() ) + " report " + shell_quote( db ) + " -o " + shell_quote( html );
   ASSERT_EQ( run_shell( report + " --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0' --facet num_obstacles >/dev/null" ).status, 0 );
   const std::string page = slurp( html );
   EXPECT_NE( page.find( "id=\"comparison\" data-verdict=\"regression\"" ), std::string::npos );
   EXPECT_NE( page.find( "data-attribute=\"time\" data-verdict=\"regression\"" ), std::string::npos );
   EXPECT_NE( page.find( "baseline: version=OMPL 1.5.2" ), std::string::npos );
   // num_obstacles is 1 and 0 in the rows of the shown (newest) version: a panel each.
   EXPECT_NE( page.find( "data-facet=\"num_obstacles\"" ), std::string::npos );
   for( const char* value : { "data-value=\"0\"", "data-value=\"1\"" } ) {
      EXPECT_NE( page.find( value ), std::string::npos ) << value;
   }
   EXPECT_EQ( run_shell( "/usr/bin/python3 " + shell_quote( source_dir() / "tests" / "analysis" / "report" / "check_html.py" ) + ' ' + shell_quote( html ) + " >/dev/null" ).status, 0 );
   // Two planners instead of two versions.
   ASSERT_EQ( run_shell( report + " --planners RRTConnect,RRT >/dev/null" ).status, 0 );
   // RRTConnect ran in two versions: each is compared with RRT's runs of that version.
   EXPECT_NE( slurp( html ).find( "maze (version OMPL 1.6.0) / RRTConnect -&gt; RRT" ), std::string::npos );
   EXPECT_EQ( run_shell( report + " --facet no_such_column >/dev/null 2>&1" ).status, 1 );
   EXPECT_EQ( run_shell( report + " --baseline novalue >/dev/null 2>&1" ).status, 2 );
   EXPECT_EQ( run_shell( report + " --baseline version=none --candidate 'version=OMPL 1.6.0' >/dev/null 2>&1" ).status, 2 );
}
