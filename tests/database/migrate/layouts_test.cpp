// Every layout, from fixtures/db/*.sql: detection, migration, the result column by
// column and value by value, and a second migration that changes nothing.
#include <gtest/gtest.h>

#include "benchlog/migrate.hpp"
#include "benchlog/sqlite.hpp"
#include "db_util.hpp"

namespace benchlog::test {
namespace {

namespace m = benchlog::migrate;

std::vector< int > step_numbers( const m::report& r )
{
   std::vector< int > out;
   for( const auto& s : r.steps ) {
      out.push_back( s.number );
   }
   return out;
}

struct expectation {
   std::string fixture;
   m::layout layout;
   std::vector< int > steps;
   long long experiments;
   long long runs;
   long long progress;
};

const std::vector< expectation >& expectations()
{
   static const std::vector< expectation > all = {
      { "moveit-legacy", m::layout::moveit_legacy, { 1, 2, 5 }, 2, 8, 0 },
      { "ompl-0.14", m::layout::ompl_per_planner, { 1, 2, 5 }, 2, 6, 4 },
      { "ompl-pre-1.0", m::layout::ompl_pre_1_0, { 2, 5 }, 1, 4, 5 },
      { "ompl-1.x", m::layout::ompl_1_x, { 2, 4, 5 }, 2, 6, 5 },
      { "moveit-script-1", m::layout::moveit_script, { 2, 3, 4, 5 }, 1, 4, 0 },
      { "moveit-script-2", m::layout::moveit_script, { 2, 3, 4, 5 }, 3, 6, 0 },
   };
   return all;
}

void PrintTo( const expectation& e, std::ostream* os )
{
   *os << e.fixture;
}

class each_layout : public ::testing::TestWithParam< expectation > {};

TEST_P( each_layout, migrates_to_the_current_layout_and_a_second_time_changes_nothing )
{
   const expectation& e = GetParam();
   memory_dir dir;
   const auto path = make_fixture( dir, e.fixture );

   const m::detected_layout before = m::detect_file( path.string() );
   EXPECT_EQ( before.kind, e.layout ) << m::to_string( before.kind );

   // --check predicts the steps and writes nothing.
   const std::string original = read_bytes( path );
   const m::report predicted = m::check_file( path.string() );
   EXPECT_EQ( read_bytes( path ), original );
   EXPECT_EQ( step_numbers( predicted ), e.steps );

   const m::report r = m::migrate_file( path.string() );
   EXPECT_EQ( r.before.kind, e.layout );
   EXPECT_EQ( step_numbers( r ), e.steps );
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::benchlog );
   expect_planner_arena_reads( path );

   db d( path, true );
   EXPECT_EQ( d.count( "PRAGMA user_version" ), m::current_version() );
   EXPECT_EQ( d.count( "SELECT count(*) FROM experiments" ), e.experiments );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), e.runs );
   EXPECT_EQ( d.count( "SELECT count(*) FROM progress" ), e.progress );
   // Each applied step is recorded, with what it changed.
   const auto recorded = d.rows( "SELECT step, name, applied_at, summary FROM benchlog_migrations ORDER BY step" );
   ASSERT_EQ( recorded.size(), e.steps.size() );
   for( std::size_t i = 0; i < recorded.size(); ++i ) {
      EXPECT_EQ( recorded[ i ][ 0 ], "i:" + std::to_string( e.steps[ i ] ) );
      EXPECT_EQ( recorded[ i ][ 1 ], std::string( "t:" ) + r.steps[ i ].name );
      EXPECT_EQ( recorded[ i ][ 2 ].size(), 22u ) << recorded[ i ][ 2 ];   // t:YYYY-MM-DDTHH:MM:SSZ
      EXPECT_NE( recorded[ i ][ 3 ], "null" );
   }

   // Running it again changes nothing, not even a byte.
   const std::string migrated = read_bytes( path );
   const m::report again = m::migrate_file( path.string() );
   EXPECT_FALSE( again.changed() );
   EXPECT_EQ( again.before.kind, m::layout::benchlog );
   EXPECT_EQ( read_bytes( path ), migrated );
   EXPECT_FALSE( m::check_file( path.string() ).changed() );
}

TEST_P( each_layout, tables_have_the_current_layout_column_by_column )
{
   const expectation& e = GetParam();
   memory_dir dir;
   const auto path = make_fixture( dir, e.fixture );
   m::migrate_file( path.string() );

   // The reference layout as benchlog::sqlite creates it.
   const auto fresh_path = dir / "fresh.db";
   {
      db fresh( fresh_path );
      benchlog::sqlite::create_schema( fresh.get() );
   }
   db fresh( fresh_path, true );
   db d( path, true );
   for( const char* table : { "experiments", "plannerConfigs", "enums", "runs", "progress", "benchlog_logs" } ) {
      const auto expected = fresh.columns( table );
      const auto actual = d.columns( table );
      ASSERT_GE( actual.size(), expected.size() ) << table;
      for( std::size_t i = 0; i < expected.size(); ++i ) {
         EXPECT_EQ( actual[ i ], expected[ i ] ) << table << " column " << i;
      }
   }
   // The fixed tables' keys as the reference declares them.
   EXPECT_EQ( d.one( "SELECT sql FROM sqlite_master WHERE name = 'experiments'" ).substr( 0, 80 ), fresh.one( "SELECT sql FROM sqlite_master WHERE name = 'experiments'" ).substr( 0, 80 ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM pragma_index_list('progress') WHERE origin = 'pk'" ), 1 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM pragma_index_list('enums') WHERE origin = 'pk'" ), 1 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM pragma_foreign_key_list('runs')" ), 2 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM pragma_foreign_key_list('progress')" ), 1 );
}

INSTANTIATE_TEST_SUITE_P( fixtures, each_layout, ::testing::ValuesIn( expectations() ), []( const auto& param_info ) {
   std::string name = param_info.param.fixture;
   for( char& c : name ) {
      c = std::isalnum( static_cast< unsigned char >( c ) ) ? c : '_';
   }
   return name;
} );

TEST( migrate_values, legacy_moveit_runs_become_runs_in_the_references_order )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-legacy" );
   m::migrate_file( path.string() );
   db d( path, true );
   // Sorted property columns after the three ids; goal_name kept per run.
   EXPECT_EQ( d.column_names( "runs" ), ( std::vector< std::string >{ "id", "experimentid", "plannerid", "goal_name", "param_range", "path_plan_correct", "path_plan_length", "process_time", "solved", "total_time" } ) );
   EXPECT_EQ( d.columns( "runs" )[ 3 ].second, "VARCHAR(100)" );
   // Ids by experiment, planner, then as stored.
   EXPECT_EQ( d.rows( "SELECT id, experimentid, plannerid, total_time FROM runs ORDER BY id" ),
              ( std::vector< std::vector< std::string > >{ { "i:1", "i:1", "i:1", "r:0.54282838499999997" },
                                                          { "i:2", "i:1", "i:1", "r:0.40294879500000003" },
                                                          { "i:3", "i:1", "i:1", "r:10.0000021" },
                                                          { "i:4", "i:1", "i:2", "r:0.38813448099999998" },
                                                          { "i:5", "i:1", "i:2", "r:10" },
                                                          { "i:6", "i:2", "i:1", "r:0.10000000000000001" },
                                                          { "i:7", "i:2", "i:1", "r:0.20000000000000001" },
                                                          { "i:8", "i:2", "i:2", "r:1.5" } } ) );
   EXPECT_EQ( d.rows( "SELECT goal_name, param_range, path_plan_length, process_time, solved FROM runs WHERE id = 4" )[ 0 ],
              ( std::vector< std::string >{ "t:industrial.top_bin_right_01", "r:0.37", "r:5.7060224524912799", "r:0.023605464", "i:1" } ) );
   EXPECT_EQ( d.rows( "SELECT * FROM plannerConfigs ORDER BY id" ), ( std::vector< std::vector< std::string > >{ { "i:1", "t:OMPL_RRTConnect", "t:" }, { "i:2", "t:OMPL_right_arm[TRRTkConfigDefault]", "t:" } } ) );
   // What the reference's --moveit mode stores for the same logs.
   EXPECT_EQ( d.rows( "SELECT memorylimit, runcount, version, cpuinfo, seed FROM experiments WHERE id = 1" )[ 0 ], ( std::vector< std::string >{ "r:0", "i:-1", "t:OMPL 0.0.0", "null", "t:0" } ) );
   EXPECT_EQ( d.rows( "SELECT name, totaltime, timelimit, hostname, date, setup FROM experiments WHERE id = 2" )[ 0 ], ( std::vector< std::string >{ "t:kitchen", "r:12.25", "r:5", "t:ros_monster", "t:2013-05-02T09:04:00.000001", "t:" } ) );
   // The AUTOINCREMENT counter survives the rebuild (experiment 3 was deleted once).
   EXPECT_EQ( d.count( "SELECT seq FROM sqlite_sequence WHERE name = 'experiments'" ), 3 );
   // No time column: the views use total_time, as the reference's --moveit mode.
   EXPECT_NE( d.one( "SELECT sql FROM sqlite_master WHERE name = 'bestPlannerConfigs'" ).find( "total_time" ), std::string::npos );
   EXPECT_EQ( d.rows( "SELECT plannerid, avg_solved FROM bestPlannerConfigs ORDER BY plannerid" ), ( std::vector< std::vector< std::string > >{ { "i:1", "r:0.80000000000000004" }, { "i:2", "r:0.66666666666666663" } } ) );
   for( const char* gone : { "known_planner_configs", "planner_OMPL_RRTConnect", "planner_OMPL_right_arm[TRRTkConfigDefault]" } ) {
      EXPECT_EQ( d.count( std::string( "SELECT count(*) FROM sqlite_master WHERE name = '" ) + gone + "'" ), 0 ) << gone;
   }
}

TEST( migrate_values, ompl_per_planner_tables_keep_progress_and_enums )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "ompl-0.14" );
   const m::report r = m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.rows( "SELECT id, experimentid, plannerid, best_cost, iterations, status, time FROM runs ORDER BY id" ),
              ( std::vector< std::vector< std::string > >{ { "i:1", "i:1", "i:1", "null", "null", "i:6", "r:0.125" },
                                                          { "i:2", "i:1", "i:1", "null", "null", "i:4", "r:5" },
                                                          { "i:3", "i:1", "i:2", "r:10.5", "i:1500", "i:6", "r:5" },
                                                          { "i:4", "i:1", "i:2", "null", "i:900", "i:4", "r:5" },
                                                          { "i:5", "i:1", "i:3", "null", "null", "i:6", "r:0.0625" },
                                                          { "i:6", "i:2", "i:1", "null", "null", "i:6", "r:0.5" } } ) );
   // Progress of RRT* runs 1 and 2 of its table: new run ids 3 and 4; the repeated (run, time) is dropped as the reference drops it.
   EXPECT_EQ( d.rows( "SELECT runid, time, best_cost, iterations FROM progress ORDER BY runid, time" ),
              ( std::vector< std::vector< std::string > >{ { "i:3", "r:0.050000000000000003", "r:12", "i:10" }, { "i:3", "r:5", "r:10.5", "i:1500" }, { "i:4", "r:0.050000000000000003", "null", "i:5" }, { "i:4", "r:5", "null", "i:900" } } ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM enums WHERE name = 'status'" ), 8 );
   EXPECT_EQ( d.rows( "SELECT name, settings FROM plannerConfigs WHERE id = 3" )[ 0 ], ( std::vector< std::string >{ "t:geometric_RRT", "t:goal_bias = 0.05\n;range = 0.3\n;" } ) );
   EXPECT_EQ( d.rows( "SELECT seed, typeof(seed), version FROM experiments WHERE id = 1" )[ 0 ], ( std::vector< std::string >{ "t:2906143926", "t:text", "t:OMPL 0.0.0" } ) );
   EXPECT_EQ( d.count( "SELECT seq FROM sqlite_sequence WHERE name = 'experiments'" ), 5 );
   // The views over the old planner tables are gone (and said so); the user's own view stays.
   EXPECT_EQ( d.count( "SELECT count(*) FROM sqlite_master WHERE type = 'view' AND name LIKE 'best\\_%' ESCAPE '\\'" ), 0 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM my_hosts" ), 2 );
   ASSERT_EQ( r.notes.size(), 2u );
   EXPECT_NE( r.notes[ 0 ].find( "best_cubicles_geometric_RRT" ), std::string::npos );
}

TEST( migrate_values, pre_1_0_experiments_get_version_and_cpuinfo )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "ompl-pre-1.0" );
   std::vector< std::vector< std::string > > runs_before;
   std::vector< std::vector< std::string > > progress_before;
   {
      db d( path, true );
      runs_before = d.rows( "SELECT * FROM runs ORDER BY id" );
      progress_before = d.rows( "SELECT * FROM progress ORDER BY runid, time" );
   }
   m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.rows( "SELECT * FROM runs ORDER BY id" ), runs_before );
   EXPECT_EQ( d.rows( "SELECT * FROM progress ORDER BY runid, time" ), progress_before );
   EXPECT_EQ( d.rows( "SELECT * FROM experiments" )[ 0 ], ( std::vector< std::string >{ "i:1", "t:Twistycool", "r:30.5", "r:10", "r:1000", "i:2", "t:OMPL 0.0.0", "t:rice", "null", "t:2014-03-01T10:00:00.000001", "t:1398719191", "t:Planning problem setup\n" } ) );
}

TEST( migrate_values, ompl_1_x_text_values_become_numbers_or_null )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "ompl-1.x" );
   m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.column_names( "experiments" ).size(), 14u );
   EXPECT_EQ( d.columns( "experiments" )[ 12 ], ( std::pair< std::string, std::string >{ "wallheight", "REAL" } ) );
   EXPECT_EQ( d.columns( "experiments" )[ 13 ], ( std::pair< std::string, std::string >{ "num_obstacles", "INTEGER" } ) );
   EXPECT_EQ( d.rows( "SELECT seed, wallheight, num_obstacles FROM experiments ORDER BY id" ), ( std::vector< std::vector< std::string > >{ { "t:3179363653", "r:0.90000000000000002", "i:3" }, { "t:12", "r:10.5", "i:4" } } ) );
   EXPECT_EQ( d.rows( "SELECT memory, simplification_time, solution_length, time FROM runs WHERE id = 5" )[ 0 ], ( std::vector< std::string >{ "r:1.25", "r:0.0015", "r:10.3398", "r:0.01" } ) );
   EXPECT_EQ( d.rows( "SELECT solution_length FROM runs WHERE id IN (2, 4) ORDER BY id" ), ( std::vector< std::vector< std::string > >{ { "null" }, { "null" } } ) );
   EXPECT_EQ( d.rows( "SELECT memory, time FROM runs WHERE id = 6" )[ 0 ], ( std::vector< std::string >{ "r:2.5", "r:1" } ) );
   // Untouched values stay as they were.
   EXPECT_EQ( d.rows( "SELECT * FROM runs WHERE id = 1" )[ 0 ], ( std::vector< std::string >{ "i:1", "i:1", "i:1", "i:0", "i:12", "r:1.5", "r:0.001", "r:3.25", "i:1", "i:6", "r:0.012500000000000001" } ) );
   EXPECT_EQ( d.rows( "SELECT best_cost FROM progress WHERE runid = 4 ORDER BY time" ), ( std::vector< std::vector< std::string > >{ { "null" }, { "null" } } ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM enums" ), 9 );
   // With simplification_time, the views add it to time, as the reference's.
   EXPECT_NE( d.one( "SELECT sql FROM sqlite_master WHERE name = 'bestPlannerConfigs'" ).find( "time + simplification_time" ), std::string::npos );
}

TEST( migrate_values, moveit_script_all_experiments_removed_and_booleans_fixed )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-2" );
   {
      db d( path, true );
      EXPECT_EQ( d.one( "SELECT max(avg_solved) FROM bestPlannerConfigs" ), "r:0" );   // the bug: text 'true' averages to 0
   }
   const m::report r = m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.rows( "SELECT id, name FROM experiments ORDER BY id" ), ( std::vector< std::vector< std::string > >{ { "i:2", "t:0" }, { "i:4", "t:0" }, { "i:5", "t:1" } } ) );
   // The originals keep their ids; the copies (every second id) are gone.
   EXPECT_EQ( d.rows( "SELECT group_concat(id) FROM (SELECT id FROM runs ORDER BY id)" )[ 0 ][ 0 ], "t:1,3,5,7,9,11" );
   EXPECT_EQ( d.rows( "SELECT solved, final_path_correct, path_plan_correct FROM runs ORDER BY id" ),
              ( std::vector< std::vector< std::string > >{ { "i:1", "i:1", "i:1" }, { "i:0", "i:0", "i:0" }, { "i:1", "i:1", "i:1" }, { "i:1", "i:1", "i:0" }, { "i:1", "i:1", "i:1" }, { "i:1", "i:1", "i:1" } } ) );
   EXPECT_EQ( d.rows( "SELECT average_waypoint_distance FROM runs WHERE id = 3" )[ 0 ][ 0 ], "r:1.7976900000000001e+308" );   // DBL_MAX stays
   EXPECT_EQ( d.rows( "SELECT plannerid, avg_solved FROM bestPlannerConfigs ORDER BY plannerid" ), ( std::vector< std::vector< std::string > >{ { "i:1", "r:1" }, { "i:2", "r:0.66666666666666663" } } ) );
   EXPECT_EQ( d.rows( "SELECT seed, typeof(seed) FROM experiments WHERE id = 2" )[ 0 ], ( std::vector< std::string >{ "t:0", "t:text" } ) );
   EXPECT_EQ( d.one( "SELECT sql FROM sqlite_master WHERE name = 'experiments'" ).find( "ON CONFLICT" ), std::string::npos );
   EXPECT_TRUE( r.notes.empty() );
}

TEST( migrate_values, moveit_1_nan_text_becomes_null )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-1" );
   m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.rows( "SELECT id, average_waypoint_distance FROM runs ORDER BY id" ), ( std::vector< std::vector< std::string > >{ { "i:1", "r:0.012500000000000001" }, { "i:3", "null" }, { "i:5", "r:1.7976900000000001e+308" }, { "i:7", "r:0.5" } } ) );
   EXPECT_EQ( d.rows( "SELECT id, name, cpuinfo FROM experiments" ), ( std::vector< std::vector< std::string > >{ { "i:2", "t:Start1_Pick1", "null" } } ) );
}

TEST( migrate_values, keep_all_experiments_keeps_them )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-2" );
   m::options o;
   o.keep_all_experiments = true;
   const m::report r = m::migrate_file( path.string(), o );
   EXPECT_EQ( step_numbers( r ), ( std::vector< int >{ 2, 4, 5 } ) );
   db d( path, true );
   EXPECT_EQ( d.count( "SELECT count(*) FROM experiments WHERE name = 'all_experiments'" ), 2 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 12 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs WHERE typeof(solved) = 'text'" ), 0 );
   expect_planner_arena_reads( path );
   // Once in the current layout, a later migrate leaves them alone.
   EXPECT_FALSE( m::migrate_file( path.string() ).changed() );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 12 );
}

TEST( migrate_values, all_experiments_that_is_not_a_copy_is_kept )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-2" );
   {
      db d( path );
      d.exec( "UPDATE runs SET time = 99 WHERE id = 2" );   // a run of all_experiments 1 without an original
   }
   const m::report r = m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.rows( "SELECT id FROM experiments WHERE name = 'all_experiments'" ), ( std::vector< std::vector< std::string > >{ { "i:1" } } ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 6 + 2 );
   ASSERT_EQ( r.notes.size(), 1u );
   EXPECT_NE( r.notes[ 0 ].find( "experiment 1 'all_experiments' kept: 1 of its runs is not a copy" ), std::string::npos ) << r.notes[ 0 ];
}

TEST( migrate_values, copies_found_when_not_right_after_their_original )
{
   // all_experiments appended at the end (not MoveIt's interleaving): found by value.
   memory_dir dir;
   const auto path = make_fixture( dir, "ompl-1.x" );
   {
      db d( path );
      d.exec( "INSERT INTO experiments (id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup) VALUES (3, 'all_experiments', 6.8, 6.8, 6.8, 4, 'OMPL 1.3.2', 'LUA', 'None', '2018-07-08 13:58:32', 0, '')" );
      d.exec( "INSERT INTO runs (experimentid, plannerid, approximate_solution, graph_states, memory, simplification_time, solution_length, solved, status, time) SELECT 3, plannerid, approximate_solution, graph_states, memory, simplification_time, solution_length, solved, status, time FROM runs ORDER BY id DESC" );
   }
   m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.count( "SELECT count(*) FROM experiments" ), 2 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 6 );
}

TEST( migrate_values, hostile_column_names_survive_the_rebuild )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-1" );
   {
      db d( path );
      d.exec( "ALTER TABLE experiments ADD COLUMN \"order\" INTEGER" );
      d.exec( "ALTER TABLE experiments ADD COLUMN \"x\"\"y); DROP TABLE runs; --\" REAL" );
      d.exec( "UPDATE experiments SET \"order\" = 7, \"x\"\"y); DROP TABLE runs; --\" = 0.5" );
      d.exec( "CREATE INDEX experiments_by_name ON experiments (name)" );
      d.exec( "CREATE VIEW \"my view\" AS SELECT \"order\" FROM experiments" );
   }
   m::migrate_file( path.string() );
   db d( path, true );
   EXPECT_EQ( d.rows( "SELECT \"order\", \"x\"\"y); DROP TABLE runs; --\" FROM experiments" ), ( std::vector< std::vector< std::string > >{ { "i:7", "r:0.5" } } ) );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 4 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM sqlite_master WHERE name = 'experiments_by_name'" ), 1 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM \"my view\"" ), 1 );
   expect_planner_arena_reads( path );
}

TEST( migrate_values, empty_database_gets_the_current_layout )
{
   memory_dir dir;
   const auto path = dir / "empty.db";
   write_bytes( path, "" );
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::empty );
   const m::report r = m::migrate_file( path.string() );
   EXPECT_EQ( step_numbers( r ), ( std::vector< int >{ 5 } ) );
   expect_planner_arena_reads( path );
}

TEST( migrate_values, reference_layout_only_needs_the_last_step )
{
   memory_dir dir;
   const auto path = dir / "reference.db";
   {
      db d( path );
      benchlog::sqlite::create_schema( d.get() );
      d.exec( "DROP TABLE benchlog_logs; PRAGMA user_version = 0" );
   }
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::ompl_reference );
   const m::report r = m::migrate_file( path.string() );
   EXPECT_EQ( step_numbers( r ), ( std::vector< int >{ 5 } ) );
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::benchlog );
}

TEST( migrate_catalogue, steps_are_numbered_in_order )
{
   const auto& s = m::steps();
   ASSERT_EQ( s.size(), 5u );
   for( std::size_t i = 0; i < s.size(); ++i ) {
      EXPECT_EQ( s[ i ].number, int( i + 1 ) );
      EXPECT_GT( std::string( s[ i ].why ).size(), 20u );
   }
   EXPECT_STREQ( m::to_string( m::layout::moveit_legacy ), "moveit-legacy" );
}

}  // namespace
}  // namespace benchlog::test
