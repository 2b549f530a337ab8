// `benchlog migrate` and `benchlog info` as a user runs them: output and exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "db_util.hpp"

namespace benchlog::test {
namespace {

// benchlog with these arguments (split by the shell); standard output and error together in out.
process_result run( const std::string& arguments )
{
   process_options o;
   o.merge_stderr = true;
   return run_shell( shell_quote( benchlog_exe().string() ) + " " + arguments, o );
}

bool contains( const std::string& text, const std::string& part )
{
   return text.find( part ) != std::string::npos;
}

TEST( migrate_cli, check_then_migrate_then_nothing_to_do )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-2" );
   const std::string original = read_bytes( path );

   const process_result check = run( "migrate --check " + path.string() );
   EXPECT_EQ( check.status, 1 ) << check.out;
   EXPECT_TRUE( contains( check.out, "layout moveit-script" ) ) << check.out;
   EXPECT_TRUE( contains( check.out, "would apply step 3 (all-experiments)" ) ) << check.out;
   EXPECT_TRUE( contains( check.out, "runs.solved: 6 text booleans (true/false) -> 1/0" ) ) << check.out;
   EXPECT_EQ( read_bytes( path ), original );

   const process_result migrate = run( "migrate " + path.string() );
   EXPECT_EQ( migrate.status, 0 ) << migrate.out;
   EXPECT_TRUE( contains( migrate.out, "applied step 5 (benchlog-layout)" ) ) << migrate.out;
   EXPECT_TRUE( contains( migrate.out, "migrated to the current layout" ) ) << migrate.out;

   const process_result again = run( "migrate " + path.string() );
   EXPECT_EQ( again.status, 0 );
   EXPECT_TRUE( contains( again.out, "nothing to do" ) ) << again.out;
   EXPECT_EQ( run( "migrate --check " + path.string() ).status, 0 );
}

TEST( migrate_cli, keep_all_experiments )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-1" );
   EXPECT_EQ( run( "migrate -q --keep-all-experiments " + path.string() ).status, 0 );
   db d( path, true );
   EXPECT_EQ( d.count( "SELECT count(*) FROM experiments WHERE name = 'all_experiments'" ), 1 );
}

TEST( migrate_cli, exit_codes_of_bad_input )
{
   memory_dir dir;
   const auto text = dir / "text.db";
   write_bytes( text, "hello\n" );
   const process_result not_sqlite = run( "migrate " + text.string() );
   EXPECT_EQ( not_sqlite.status, 1 );
   EXPECT_TRUE( contains( not_sqlite.out, "benchlog migrate: error: " + text.string() + ": not an SQLite database" ) ) << not_sqlite.out;

   const auto unknown = dir / "unknown.db";
   {
      db d( unknown );
      d.exec( "CREATE TABLE t (x)" );
   }
   const process_result unknown_layout = run( "migrate " + unknown.string() );
   EXPECT_EQ( unknown_layout.status, 1 );
   EXPECT_TRUE( contains( unknown_layout.out, "not a benchmark database layout that benchlog knows" ) ) << unknown_layout.out;

   const process_result missing = run( "migrate " + ( dir / "missing.db" ).string() );
   EXPECT_EQ( missing.status, 3 );
   EXPECT_TRUE( contains( missing.out, "No such file or directory" ) ) << missing.out;

   const auto read_only = make_fixture( dir, "ompl-1.x" );
   fs::permissions( read_only, fs::perms::owner_read );
   const process_result ro = run( "migrate " + read_only.string() );
   EXPECT_EQ( ro.status, 3 );
   EXPECT_TRUE( contains( ro.out, "the file is read-only" ) ) << ro.out;

   EXPECT_EQ( run( "migrate" ).status, 2 );
   EXPECT_EQ( run( "migrate --no-such-option x.db" ).status, 2 );
}

TEST( info_cli, a_database )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-2" );
   const process_result r = run( "info " + path.string() );
   EXPECT_EQ( r.status, 0 ) << r.out;
   for( const char* part : { "SQLite database, layout moveit-script, user_version 0", "experiments: 5", "planners: 2", "runs: 12, progress rows: 0",
                             "1 RRTConnectkConfigDefault (ompl): 6 runs", "run properties (7): average_waypoint_distance REAL, final_path_correct BOOLEAN",
                             "benchlog migrate would apply:", "step 3 (all-experiments)", "experiment 3 'all_experiments' removed with its 4 runs" } ) {
      EXPECT_TRUE( contains( r.out, part ) ) << part << "\n" << r.out;
   }
   run( "migrate -q " + path.string() );
   const process_result after = run( "info " + path.string() );
   EXPECT_TRUE( contains( after.out, "layout benchlog, user_version 1" ) ) << after.out;
   EXPECT_TRUE( contains( after.out, "benchlog migrate: nothing to do" ) ) << after.out;
   EXPECT_TRUE( contains( after.out, "step 4 (values) at " ) ) << after.out;
}

TEST( info_cli, a_legacy_database_as_json )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-legacy" );
   const process_result r = run( "info --format json " + path.string() );
   ASSERT_EQ( r.status, 0 ) << r.out;
   const auto j = nlohmann::json::parse( r.out );
   EXPECT_EQ( j[ "layout" ], "moveit-legacy" );
   EXPECT_EQ( j[ "runs" ], 8 );
   EXPECT_EQ( j[ "experiments" ].size(), 2u );
   EXPECT_EQ( j[ "experiments" ][ 0 ][ "runs" ], 5 );
   EXPECT_EQ( j[ "planners" ][ 1 ][ "name" ], "OMPL_right_arm[TRRTkConfigDefault]" );
   EXPECT_EQ( j[ "run_properties" ].size(), 7u );
   ASSERT_EQ( j[ "migrate" ].size(), 3u );
   EXPECT_EQ( j[ "migrate" ][ 0 ][ "name" ], "per-planner-tables" );
}

TEST( info_cli, a_log_and_bad_files )
{
   const process_result r = run( "info " + ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string() );
   EXPECT_EQ( r.status, 0 ) << r.out;
   for( const char* part : { "log, dialect ompl, valid", "experiment: base", "version: OMPL 1.6.0", "planners: 2", "runs: 4", "num_obstacles INTEGER = 1" } ) {
      EXPECT_TRUE( contains( r.out, part ) ) << part << "\n" << r.out;
   }
   memory_dir dir;
   const auto unknown = dir / "unknown.db";
   {
      db d( unknown );
      d.exec( "CREATE TABLE t (x)" );
   }
   const process_result u = run( "info " + unknown.string() );
   EXPECT_EQ( u.status, 1 );
   EXPECT_TRUE( contains( u.out, "layout unknown" ) ) << u.out;
   EXPECT_TRUE( contains( u.out, "tables: t" ) ) << u.out;
   EXPECT_EQ( run( "info " + ( dir / "missing.log" ).string() ).status, 3 );
}

TEST( merge_cli, databases_and_logs_in_one_call )
{
   memory_dir dir;
   const auto source = make_fixture( dir, "moveit-script-2" );
   const auto legacy = make_fixture( dir, "moveit-legacy" );
   const std::string source_bytes = read_bytes( source );
   const auto target = dir / "target.db";
   const std::string log = ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string();
   const process_result r = run( "merge -d " + target.string() + " " + log + " " + source.string() + " " + legacy.string() );
   EXPECT_EQ( r.status, 0 ) << r.out;
   EXPECT_TRUE( contains( r.out, "database " + source.string() + " merged (3 experiments, 6 runs, 0 progress rows" ) ) << r.out;
   EXPECT_TRUE( contains( r.out, "a copy of it was migrated from the layout moveit-legacy first (steps 1, 2, 5)" ) ) << r.out;
   EXPECT_TRUE( contains( r.out, "1 log merged (2 runs)" ) ) << r.out;
   EXPECT_EQ( read_bytes( source ), source_bytes );
   {
      db d( target, true );
      EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 2 + 6 + 8 );
      EXPECT_EQ( d.count( "SELECT count(*) FROM experiments" ), 1 + 3 + 2 );
   }
   expect_planner_arena_reads( target );
   const std::string merged = read_bytes( target );
   const process_result again = run( "merge -d " + target.string() + " " + source.string() );
   EXPECT_EQ( again.status, 0 ) << again.out;
   EXPECT_TRUE( contains( again.out, "(0 experiments, 0 runs, 0 progress rows, 3 experiments skipped (already in the target))" ) ) << again.out;
   EXPECT_EQ( read_bytes( target ), merged );
}

TEST( merge_cli, a_target_in_an_old_layout_is_refused )
{
   memory_dir dir;
   const auto target = make_fixture( dir, "ompl-1.x" );
   const std::string bytes = read_bytes( target );
   const process_result r = run( "merge -d " + target.string() + " " + ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string() );
   EXPECT_EQ( r.status, 1 ) << r.out;
   EXPECT_TRUE( contains( r.out, "has the layout ompl-1.x" ) ) << r.out;
   EXPECT_TRUE( contains( r.out, "run 'benchlog migrate " + target.string() + "' first" ) ) << r.out;
   EXPECT_EQ( read_bytes( target ), bytes );
   EXPECT_EQ( run( "migrate -q " + target.string() ).status, 0 );
   EXPECT_EQ( run( "merge -q -d " + target.string() + " " + ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string() ).status, 0 );
}

TEST( merge_cli, a_failing_database_input )
{
   memory_dir dir;
   const auto target = dir / "target.db";
   ASSERT_EQ( run( "merge -q -d " + target.string() + " " + ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string() ).status, 0 );
   const std::string bytes = read_bytes( target );
   const auto unknown = dir / "unknown.db";
   {
      db d( unknown );
      d.exec( "CREATE TABLE t (x)" );
   }
   const process_result r = run( "merge -d " + target.string() + " " + unknown.string() );
   EXPECT_EQ( r.status, 1 ) << r.out;
   EXPECT_TRUE( contains( r.out, "not a benchmark database layout that benchlog knows" ) ) << r.out;
   EXPECT_EQ( read_bytes( target ), bytes );
   // --replace keeps the old database when a database input fails.
   const process_result replace = run( "merge --replace -d " + target.string() + " " + ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string() + " " + unknown.string() );
   EXPECT_EQ( replace.status, 1 ) << replace.out;
   EXPECT_TRUE( contains( replace.out, "left as it was" ) ) << replace.out;
   EXPECT_EQ( read_bytes( target ), bytes );
   // Into PostgreSQL: not this way.
   EXPECT_EQ( run( "merge -d postgresql://localhost/x " + unknown.string() ).status, 2 );
}

}  // namespace
}  // namespace benchlog::test
