// benchlog-produce: the spec syntax, problems and planners in process; the program's
// logs through Debian's ompl_benchmark_statistics, the reference reader.
#include "planners.hpp"
#include "problems.hpp"
#include "spec.hpp"
#include "process.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalState.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace benchlog::produce;

namespace {

// ---- Helpers ----

std::string read_file( const fs::path& path )
{
   std::ifstream in( path, std::ios::binary );
   std::ostringstream out;
   out << in.rdbuf();
   return out.str();
}

// A scratch folder per test, removed afterwards.
using scratch = benchlog::test::temp_dir;

struct result : benchlog::test::process_result {
   double seconds = 0;
};

// Runs a program in dir with stdout and stderr captured.
result run_in( const fs::path& dir, const std::string& program, const std::vector< std::string >& args )
{
   std::vector< std::string > argv{ program };
   argv.insert( argv.end(), args.begin(), args.end() );
   benchlog::test::process_options o;
   o.directory = dir;
   const auto start = std::chrono::steady_clock::now();
   result r;
   static_cast< benchlog::test::process_result& >( r ) = benchlog::test::run( argv, o );
   r.seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
   return r;
}

result produce( const fs::path& dir, const std::vector< std::string >& args )
{
   return run_in( dir, BENCHLOG_PRODUCE_EXE, args );
}

bool have_reader()
{
   return fs::exists( BENCHLOG_OMPL_BENCHMARK_STATISTICS );
}

using rows = std::vector< std::vector< std::string > >;

rows query( const fs::path& db, const std::string& sql )
{
   sqlite3* handle = nullptr;
   rows out;
   if( sqlite3_open_v2( db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr ) != SQLITE_OK ) {
      ADD_FAILURE() << "cannot open " << db;
      sqlite3_close( handle );
      return out;
   }
   sqlite3_stmt* statement = nullptr;
   if( sqlite3_prepare_v2( handle, sql.c_str(), -1, &statement, nullptr ) != SQLITE_OK ) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg( handle );
   }
   else {
      while( sqlite3_step( statement ) == SQLITE_ROW ) {
         std::vector< std::string > row;
         for( int i = 0; i < sqlite3_column_count( statement ); ++i ) {
            const auto* text = sqlite3_column_text( statement, i );
            row.emplace_back( text ? reinterpret_cast< const char* >( text ) : "NULL" );
         }
         out.push_back( std::move( row ) );
      }
   }
   sqlite3_finalize( statement );
   sqlite3_close( handle );
   return out;
}

std::string scalar( const fs::path& db, const std::string& sql )
{
   const auto r = query( db, sql );
   return r.empty() || r.front().empty() ? std::string() : r.front().front();
}

// Reads a log with ompl_benchmark_statistics into a fresh database; returns its path.
fs::path import( const scratch& s, const std::string& log )
{
   const auto db = s / ( log + ".db" );
   const auto r = run_in( s.path(), BENCHLOG_OMPL_BENCHMARK_STATISTICS, { log, "-d", db.string() } );
   EXPECT_EQ( r.status, 0 ) << r.out << r.err;
   return db;
}

std::map< std::string, int > runs_per_planner( const fs::path& db )
{
   std::map< std::string, int > out;
   for( const auto& row : query( db, "SELECT plannerConfigs.name, COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name" ) ) {
      out[ row[ 0 ] ] = std::stoi( row[ 1 ] );
   }
   return out;
}

std::vector< std::string > planner_names( const std::vector< ompl::base::PlannerPtr >& planners )
{
   std::vector< std::string > out;
   for( const auto& p : planners ) {
      out.push_back( p->getName() );
   }
   return out;
}

// ---- The spec syntax ----

TEST( produce_spec, name_settings_label )
{
   const auto specs = parse_spec( " RRT : range = 0.5 , goal_bias=0.1 @ fast " );
   ASSERT_EQ( specs.size(), 1u );
   EXPECT_EQ( specs[ 0 ].name, "RRT" );
   EXPECT_EQ( specs[ 0 ].label, "fast" );
   ASSERT_EQ( specs[ 0 ].settings.size(), 2u );
   EXPECT_EQ( specs[ 0 ].settings[ 0 ].key, "range" );
   EXPECT_EQ( specs[ 0 ].settings[ 0 ].value, "0.5" );
   EXPECT_EQ( format_settings( specs[ 0 ].settings ), "range=0.5,goal_bias=0.1" );
   EXPECT_TRUE( parse_spec( "PRM" )[ 0 ].settings.empty() );
}

TEST( produce_spec, sweep_is_a_product_in_order )
{
   const auto specs = parse_spec( "RRT:range=0.1|0.5,goal_bias=0|1" );
   ASSERT_EQ( specs.size(), 4u );
   std::vector< std::string > got;
   for( const auto& s : specs ) {
      got.push_back( format_settings( s.settings ) );
   }
   EXPECT_EQ( got, ( std::vector< std::string >{ "range=0.1,goal_bias=0", "range=0.1,goal_bias=1", "range=0.5,goal_bias=0", "range=0.5,goal_bias=1" } ) );
}

TEST( produce_spec, mistakes )
{
   for( const char* bad : { "", ":range=1", "RRT:range", "RRT:range=", "RRT:range=1,range=2", "R RT", "RRT:range=1|", "RRT@", "RRT@a b" } ) {
      EXPECT_THROW( parse_spec( bad ), usage_error ) << bad;
   }
}

// ---- Problems ----

TEST( produce_problems, every_problem_is_well_posed )
{
   ASSERT_GE( problem_catalog().size(), 4u );
   for( const auto& info : problem_catalog() ) {
      SCOPED_TRACE( info.name );
      auto p = make_problem( { info.name, {}, {} } );
      const auto si = p.space_information();
      si->setup();
      // The default projection must still be ours after setup (see workspace_projection).
      const auto projection = si->getStateSpace()->getDefaultProjection();
      EXPECT_NE( dynamic_cast< const workspace_projection* >( projection.get() ), nullptr );
      const auto& pdef = p.geometric ? p.geometric->getProblemDefinition() : p.control->getProblemDefinition();
      ASSERT_EQ( pdef->getStartStateCount(), 1u );
      EXPECT_TRUE( si->isValid( pdef->getStartState( 0 ) ) );
      const auto* goal = pdef->getGoal()->as< ompl::base::GoalState >();
      EXPECT_TRUE( si->isValid( goal->getState() ) );
      EXPECT_EQ( p.kind() == planner_kind::geometric, p.geometric != nullptr );
      EXPECT_FALSE( info.default_planners.empty() );
      for( const auto& planner : info.default_planners ) {
         EXPECT_NE( find_planner( planner, info.kind ), nullptr ) << planner;
      }
   }
}

TEST( produce_problems, parameters_are_checked )
{
   auto chain = make_problem( parse_spec( "chain:links=9" ).front() );
   EXPECT_EQ( chain.space_information()->getStateDimension(), 9u );
   ASSERT_EQ( chain.parameters.size(), 1u );
   EXPECT_EQ( chain.parameters[ 0 ].value, "9" );
   EXPECT_EQ( make_problem( parse_spec( "maze:gap=5e-2" ).front() ).parameters[ 0 ].value, "0.05" );
   for( const char* bad : { "nowhere", "chain:length=2", "chain:links=1", "chain:links=2.5", "chain:links=x", "maze:gap=inf", "maze:walls=99", "car:speed=1", "maze@label" } ) {
      EXPECT_THROW( make_problem( parse_spec( bad ).front() ), usage_error ) << bad;
   }
}

// ---- Planners ----

TEST( produce_planners, catalog_covers_the_issue_list )
{
   for( const char* name : { "RRT", "RRTConnect", "RRTstar", "PRM", "PRMstar", "LazyPRM", "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "SBL", "BITstar", "ABITstar", "AITstar", "InformedRRTstar", "FMT", "BFMT", "SST", "TRRT", "LBTRRT", "STRIDE", "PDST" } ) {
      EXPECT_NE( find_planner( name, planner_kind::geometric ), nullptr ) << name;
   }
   for( const char* name : { "RRT", "KPIECE1", "EST", "SST", "PDST" } ) {
      EXPECT_NE( find_planner( name, planner_kind::control ), nullptr ) << name;
   }
   const auto geometric = make_problem( { "maze", {}, {} } );
   const auto control = make_problem( { "car", {}, {} } );
   for( const auto& info : planner_catalog() ) {
      const auto planner = info.make( info.kind == planner_kind::geometric ? geometric : control );
      ASSERT_NE( planner, nullptr ) << info.name;
   }
}

TEST( produce_planners, instances_get_distinct_names )
{
   const auto p = make_problem( { "maze", {}, {} } );
   std::ostringstream warnings;
   const auto planners = make_planners( { "RRT", "RRT:range=0.5", "RRT:range=0.1|0.2@swept", "RRT:range=0.3@mine", "RRT" }, {}, p, warnings );
   EXPECT_EQ( planner_names( planners ), ( std::vector< std::string >{ "RRT", "RRT[range=0.5]", "swept[range=0.1]", "swept[range=0.2]", "mine", "RRT#2" } ) );
   std::string range;
   ASSERT_TRUE( planners[ 1 ]->params().getParam( "range", range ) );
   EXPECT_DOUBLE_EQ( std::stod( range ), 0.5 );
   ASSERT_TRUE( planners[ 3 ]->params().getParam( "range", range ) );
   EXPECT_DOUBLE_EQ( std::stod( range ), 0.2 );
   EXPECT_TRUE( warnings.str().empty() ) << warnings.str();
}

TEST( produce_planners, param_option_targets_class_or_name )
{
   const auto p = make_problem( { "maze", {}, {} } );
   std::ostringstream warnings;
   const auto planners = make_planners( { "RRT", "RRT:range=0.5", "RRTConnect" }, { "RRT.goal_bias=0.2", "RRT[range=0.5].goal_bias=0.3" }, p, warnings );
   std::string bias;
   ASSERT_TRUE( planners[ 0 ]->params().getParam( "goal_bias", bias ) );
   EXPECT_DOUBLE_EQ( std::stod( bias ), 0.2 );
   ASSERT_TRUE( planners[ 1 ]->params().getParam( "goal_bias", bias ) );
   EXPECT_DOUBLE_EQ( std::stod( bias ), 0.3 );
   EXPECT_FALSE( planners[ 2 ]->params().hasParam( "goal_bias" ) );
}

TEST( produce_planners, mistakes )
{
   const auto geometric = make_problem( { "maze", {}, {} } );
   const auto control = make_problem( { "car", {}, {} } );
   std::ostringstream warnings;
   const auto fails = [ & ]( const problem& p, std::vector< std::string > specs, std::vector< std::string > params, const std::string& expected ) {
      try {
         make_planners( specs, params, p, warnings );
         ADD_FAILURE() << "no error for " << specs.front();
      }
      catch( const usage_error& e ) {
         EXPECT_NE( std::string( e.what() ).find( expected ), std::string::npos ) << e.what();
      }
   };
   fails( geometric, { "NoSuchPlanner" }, {}, "unknown planner 'NoSuchPlanner'" );
   fails( geometric, { "rrtstar" }, {}, "did you mean RRTstar?" );
   fails( geometric, { "RRT:no_such_param=1" }, {}, "has no parameter 'no_such_param'" );
   fails( geometric, { "RRT:range=abc" }, {}, "invalid value 'abc'" );
   fails( geometric, { "RRT:range=1e999" }, {}, "invalid value" );
   fails( geometric, { "SyclopRRT" }, {}, "is a control planner" );
   fails( control, { "RRTConnect" }, {}, "is a geometric planner" );
   fails( geometric, { "RRT" }, { "PRM.max_nearest_neighbors=5" }, "no planner of that class or name" );
   fails( geometric, { "RRT" }, { "RRT.nothing=5" }, "has no parameter 'nothing'" );
   fails( geometric, { "RRT" }, { "RRT" }, "expected PLANNER.KEY=VALUE" );
}

TEST( produce_planners, changed_values_are_reported )
{
   const auto p = make_problem( { "maze", {}, {} } );
   std::ostringstream warnings;
   make_planners( { "PRM:max_nearest_neighbors=2.5" }, {}, p, warnings );
   EXPECT_NE( warnings.str().find( "was taken as 2" ), std::string::npos ) << warnings.str();
}

// ---- The program ----

TEST( produce_program, default_production_is_read_by_the_reference_reader )
{
   if( !have_reader() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics not installed";
   }
   scratch s;
   const auto r = produce( s.path(), {} );
   ASSERT_EQ( r.status, 0 ) << r.err;
   EXPECT_LT( r.seconds, 60.0 );
   EXPECT_TRUE( r.out.empty() ) << r.out;
   EXPECT_NE( r.err.find( "benchlog-default.log" ), std::string::npos ) << r.err;
   ASSERT_TRUE( fs::exists( s / "benchlog-default.log" ) );
   // Only the log is left behind: no .console file, no temporary.
   EXPECT_EQ( std::distance( fs::directory_iterator( s.path() ), fs::directory_iterator() ), 1 );  // the log

   const auto db = import( s, "benchlog-default.log" );
   EXPECT_EQ( scalar( db, "SELECT COUNT(*) FROM experiments" ), "1" );
   EXPECT_EQ( scalar( db, "SELECT name FROM experiments" ), "maze" );
   EXPECT_EQ( scalar( db, "SELECT runcount FROM experiments" ), "5" );
   EXPECT_EQ( scalar( db, "SELECT walls FROM experiments" ), "3" );
   EXPECT_EQ( runs_per_planner( db ), ( std::map< std::string, int >{ { "geometric_KPIECE1", 5 }, { "geometric_RRT", 5 }, { "geometric_RRTConnect", 5 }, { "geometric_RRTstar", 5 } } ) );
   const auto progress = query( db, "SELECT plannerConfigs.name, COUNT(DISTINCT runs.id), COUNT(*) FROM progress JOIN runs ON progress.runid = runs.id JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name" );
   ASSERT_EQ( progress.size(), 1u );
   EXPECT_EQ( progress[ 0 ][ 0 ], "geometric_RRTstar" );
   EXPECT_EQ( progress[ 0 ][ 1 ], "5" );
   EXPECT_GE( std::stoi( progress[ 0 ][ 2 ] ), 5 * 5 );  // 0.5 s sampled every 0.05 s
   // Samples before the first solution have cost inf, which the reader stores as NULL.
   EXPECT_GT( std::stoi( scalar( db, "SELECT COUNT(*) FROM progress WHERE best_cost IS NOT NULL" ) ), 0 );
   EXPECT_EQ( scalar( db, "SELECT COUNT(*) FROM runs WHERE solved = 1" ), "20" );
}

TEST( produce_program, every_problem_runs_with_a_tiny_time_limit )
{
   if( !have_reader() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics not installed";
   }
   scratch s;
   for( const auto& info : problem_catalog() ) {
      SCOPED_TRACE( info.name );
      const auto log = info.name + ".log";
      const auto r = produce( s.path(), { "--problem", info.name, "-t", "0.05", "-n", "2", "-o", log } );
      ASSERT_EQ( r.status, 0 ) << r.err;
      const auto db = import( s, log );
      const auto runs = runs_per_planner( db );
      EXPECT_EQ( runs.size(), info.default_planners.size() );
      for( const auto& planner : info.default_planners ) {
         EXPECT_EQ( runs.count( std::string( to_string( info.kind ) ) + "_" + planner ), 1u ) << planner;
      }
      for( const auto& [ name, count ] : runs ) {
         EXPECT_EQ( count, 2 ) << name;
      }
   }
}

// Debian's 1.5.2 aborts in RealVectorIdentityProjectionEvaluator unless the problem
// registers its own default projection: run every projection-based planner.
TEST( produce_program, projection_based_planners_do_not_abort )
{
   scratch s;
   auto r = produce( s.path(), { "--problem", "maze", "-t", "0.05", "-n", "1", "-p", "KPIECE1", "-p", "BKPIECE1", "-p", "LBKPIECE1", "-p", "SBL", "-p", "pSBL", "-p", "ProjEST", "-p", "STRIDE", "-p", "PDST", "-o", "maze.log" } );
   EXPECT_EQ( r.status, 0 ) << r.err;
   r = produce( s.path(), { "--problem", "car", "-t", "0.05", "-n", "1", "-p", "RRT", "-p", "KPIECE1", "-p", "EST", "-p", "SST", "-p", "PDST", "-p", "SyclopRRT", "-p", "SyclopEST", "-o", "car.log" } );
   EXPECT_EQ( r.status, 0 ) << r.err;
   const auto log = read_file( s / "car.log" );
   EXPECT_NE( log.find( "\n7 planners\ncontrol_RRT\n" ), std::string::npos );
   EXPECT_NE( log.find( "\ncontrol_PDST\n" ), std::string::npos );
}

TEST( produce_program, sweep_yields_distinct_planner_configurations )
{
   if( !have_reader() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics not installed";
   }
   scratch s;
   const auto r = produce( s.path(), { "-t", "0.05", "-n", "2", "-p", "RRT", "-p", "RRT:range=0.1|0.3", "-p", "RRT:range=0.3@custom", "-o", "sweep.log" } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   const auto db = import( s, "sweep.log" );
   EXPECT_EQ( runs_per_planner( db ), ( std::map< std::string, int >{ { "geometric_RRT", 2 }, { "geometric_RRT[range=0.1]", 2 }, { "geometric_RRT[range=0.3]", 2 }, { "geometric_custom", 2 } } ) );
   EXPECT_EQ( scalar( db, "SELECT COUNT(DISTINCT settings) FROM plannerConfigs" ), "3" );  // custom = RRT[range=0.3]
   EXPECT_NE( scalar( db, "SELECT settings FROM plannerConfigs WHERE name = 'geometric_RRT[range=0.1]'" ).find( "range = 0.1" ), std::string::npos );
}

TEST( produce_program, properties_seed_and_experiment_name )
{
   if( !have_reader() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics not installed";
   }
   scratch s;
   const auto r = produce( s.path(), { "--problem", "chain:links=4", "-p", "RRTConnect", "-t", "0.05", "-n", "1", "-s", "42", "-e", "folding", "--property", "robot TEXT=planar arm", "--property", "obstacle count INTEGER=1", "--property", "tuned BOOLEAN=true", "-o", "p.log" } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   const auto log = read_file( s / "p.log" );
   EXPECT_NE( log.find( "\nExperiment folding\n4 experiment properties\nlinks INTEGER = 4\nobstacle count INTEGER = 1\nrobot TEXT = planar arm\ntuned BOOLEAN = 1\n" ), std::string::npos ) << log.substr( 0, 300 );
   EXPECT_NE( log.find( "\n42 is the random seed\n" ), std::string::npos );
   const auto db = import( s, "p.log" );
   EXPECT_EQ( query( db, "SELECT name, seed, links, obstaclecount, robot, tuned FROM experiments" ), ( rows{ { "folding", "42", "4", "1", "planar arm", "1" } } ) );
}

TEST( produce_program, log_to_stdout )
{
   scratch s;
   const auto r = produce( s.path(), { "-p", "RRTConnect", "-t", "0.05", "-n", "1", "-o", "-" } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( r.out.rfind( "OMPL version \nExperiment maze\n", 0 ), 0u ) << r.out.substr( 0, 100 );
   EXPECT_EQ( r.out.substr( r.out.size() - 3 ), "\n.\n" );
}

TEST( produce_program, usage_errors_exit_2_and_write_nothing )
{
   scratch s;
   const std::vector< std::vector< std::string > > cases = {
      { "-p", "NoSuchPlanner" },
      { "-p", "RRT:no_such_param=1" },
      { "--param", "RRT.nothing=1" },
      { "--problem", "car", "-p", "RRTConnect" },
      { "--problem", "atlantis" },
      { "--property", "2d INTEGER=1" },
      { "--property", "name=1" },
      { "--property", "count INTEGER=many" },
      { "--property", "walls INTEGER=2" },  // maze records walls itself
      { "--property", "wall height REAL=1", "--property", "wallheight REAL=2" },  // one column, wallheight
      { "--seed", "0" },
      { "--seed", "-1" },
      { "--seed", "" },
      { "--seed", "18446744073709551616" },
      { "-t", "0" },
      { "--no-such-option" },
   };
   for( const auto& args : cases ) {
      const auto r = produce( s.path(), args );
      EXPECT_EQ( r.status, 2 ) << args[ 0 ] << ' ' << ( args.size() > 1 ? args[ 1 ] : "" ) << '\n' << r.err;
      EXPECT_NE( r.err.find( "error" ), std::string::npos ) << r.err;
      EXPECT_TRUE( r.out.empty() );
   }
   const auto unknown = produce( s.path(), { "-p", "RRTstr" } );
   EXPECT_NE( unknown.err.find( "unknown planner 'RRTstr'" ), std::string::npos ) << unknown.err;
   EXPECT_FALSE( fs::exists( s / "benchlog-default.log" ) );
}

TEST( produce_program, unwritable_output_fails_before_planning )
{
   scratch s;
   const auto r = produce( s.path(), { "-o", ( s / "missing" / "x.log" ).string() } );
   EXPECT_EQ( r.status, 3 ) << r.err;
   EXPECT_LT( r.seconds, 5.0 );
   EXPECT_EQ( produce( s.path(), { "-o", s.path().string() } ).status, 3 );
   EXPECT_EQ( std::distance( fs::directory_iterator( s.path() ), fs::directory_iterator() ), 0 );
}

TEST( produce_program, listings )
{
   scratch s;
   auto r = produce( s.path(), { "--list-problems" } );
   ASSERT_EQ( r.status, 0 );
   for( const auto& info : problem_catalog() ) {
      EXPECT_NE( r.out.find( info.name + " (" ), std::string::npos ) << info.name;
   }
   r = produce( s.path(), { "--list-planners" } );
   ASSERT_EQ( r.status, 0 );
   EXPECT_NE( r.out.find( "geometric  RRTstar" ), std::string::npos ) << r.out;
   EXPECT_NE( r.out.find( "control    SST" ), std::string::npos ) << r.out;
   r = produce( s.path(), { "--list-params", "RRTstar" } );
   ASSERT_EQ( r.status, 0 );
   EXPECT_NE( r.out.find( "  range = " ), std::string::npos ) << r.out;
   r = produce( s.path(), { "--help" } );
   ASSERT_EQ( r.status, 0 );
   EXPECT_NE( r.out.find( "--planner" ), std::string::npos );
   EXPECT_TRUE( r.err.empty() );
}

}  // namespace
