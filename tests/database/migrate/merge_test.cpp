// Database-to-database merge, and logs merged into migrated databases.
#include <gtest/gtest.h>

#include "benchlog/migrate.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "db_util.hpp"

namespace benchlog::test {
namespace {

namespace m = benchlog::migrate;

fs::path migrated_fixture( const memory_dir& dir, const std::string& name )
{
   const auto path = make_fixture( dir, name );
   m::migrate_file( path.string() );
   return path;
}

TEST( merge_databases, ids_are_remapped_and_columns_added )
{
   memory_dir dir;
   const auto target = migrated_fixture( dir, "ompl-1.x" );
   const auto source = make_fixture( dir, "moveit-script-2" );   // not migrated: its copy is
   const std::string source_bytes = read_bytes( source );

   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( read_bytes( source ), source_bytes );
   EXPECT_EQ( r.migration.before.kind, m::layout::moveit_script );
   EXPECT_EQ( r.experiments, 3u );   // the all_experiments copies are not merged
   EXPECT_EQ( r.duplicate_experiments, 0u );
   EXPECT_EQ( r.planners_added, 2u );
   EXPECT_EQ( r.runs, 6u );
   EXPECT_EQ( r.progress, 0u );
   EXPECT_EQ( r.columns_added, ( std::vector< std::string >{ "runs.\"average_waypoint_distance\" REAL", "runs.\"final_path_correct\" BOOLEAN", "runs.\"final_path_length\" REAL", "runs.\"path_plan_correct\" BOOLEAN", "runs.\"process_time\" REAL" } ) );
   expect_planner_arena_reads( target );

   db d( target, true );
   EXPECT_EQ( d.rows( "SELECT id, name, version FROM experiments ORDER BY id" ),
              ( std::vector< std::vector< std::string > >{ { "i:1", "t:experiment", "t:OMPL 1.3.2" }, { "i:2", "t:experiment", "t:OMPL 1.3.2" }, { "i:3", "t:0", "t:MoveIt 2.5.5-Alpha" }, { "i:4", "t:0", "t:MoveIt 2.5.5-Alpha" }, { "i:5", "t:1", "t:MoveIt 2.5.5-Alpha" } } ) );
   EXPECT_EQ( d.rows( "SELECT id, name FROM plannerConfigs ORDER BY id" ),
              ( std::vector< std::vector< std::string > >{ { "i:1", "t:geometric_RRT" }, { "i:2", "t:geometric_RRTstar" }, { "i:3", "t:RRTConnectkConfigDefault (ompl)" }, { "i:4", "t:PRMkConfigDefault (ompl)" } } ) );
   // The source's runs 1, 3, 5, 7, 9, 11 (experiments 2, 2, 4, 4, 5, 5) after the target's 6 runs.
   EXPECT_EQ( d.rows( "SELECT id, experimentid, plannerid, solved, time, memory FROM runs WHERE id > 6 ORDER BY id" ),
              ( std::vector< std::vector< std::string > >{ { "i:7", "i:3", "i:3", "i:1", "r:0.082973900000000003", "null" },
                                                          { "i:8", "i:3", "i:4", "i:0", "r:10", "null" },
                                                          { "i:9", "i:4", "i:3", "i:1", "r:0.079796900000000004", "null" },
                                                          { "i:10", "i:4", "i:3", "i:1", "r:0.068558400000000005", "null" },
                                                          { "i:11", "i:5", "i:4", "i:1", "r:1.25", "null" },
                                                          { "i:12", "i:5", "i:4", "i:1", "r:0.75", "null" } } ) );
   // The target's own rows are untouched.
   EXPECT_EQ( d.rows( "SELECT average_waypoint_distance, memory FROM runs WHERE id = 1" )[ 0 ], ( std::vector< std::string >{ "null", "r:1.5" } ) );
}

TEST( merge_databases, merging_again_adds_and_writes_nothing )
{
   memory_dir dir;
   const auto target = migrated_fixture( dir, "ompl-pre-1.0" );
   const auto source = make_fixture( dir, "ompl-0.14" );
   const m::merge_report first = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( first.experiments, 2u );
   EXPECT_EQ( first.runs, 6u );
   EXPECT_EQ( first.progress, 4u );
   const std::string after_first = read_bytes( target );
   const m::merge_report second = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( second.experiments, 0u );
   EXPECT_EQ( second.duplicate_experiments, 2u );
   EXPECT_EQ( second.runs, 0u );
   EXPECT_EQ( read_bytes( target ), after_first );
   // --allow-duplicates merges it again.
   m::merge_options again;
   again.allow_duplicates = true;
   const m::merge_report third = m::merge_database_file( target.string(), source.string(), again );
   EXPECT_EQ( third.experiments, 2u );
   EXPECT_EQ( third.planners_shared, 3u );
   EXPECT_EQ( third.planners_added, 0u );
   expect_planner_arena_reads( target );
}

TEST( merge_databases, progress_follows_its_runs )
{
   memory_dir dir;
   const auto target = migrated_fixture( dir, "ompl-1.x" );
   const auto source = make_fixture( dir, "ompl-pre-1.0" );
   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( r.runs, 4u );
   EXPECT_EQ( r.progress, 5u );
   db d( target, true );
   // Source runs 1 and 2 (with progress) are now 7 and 8; the planner names are shared with nothing (other settings).
   EXPECT_EQ( d.rows( "SELECT runid, time, best_cost FROM progress WHERE runid > 6 ORDER BY runid, time" ),
              ( std::vector< std::vector< std::string > >{ { "i:7", "r:0.050000000000000003", "r:120" }, { "i:7", "r:5", "r:99" }, { "i:7", "r:10", "r:95.5" }, { "i:8", "r:0.050000000000000003", "null" }, { "i:8", "r:10", "null" } } ) );
   EXPECT_EQ( d.rows( "SELECT experimentid, plannerid FROM runs WHERE id = 7" )[ 0 ], ( std::vector< std::string >{ "i:3", "i:3" } ) );
   EXPECT_EQ( r.enums_added, 0u );   // the target's 9 status values cover the source's 8
   expect_planner_arena_reads( target );
}

TEST( merge_databases, planner_configurations_are_shared_by_name_and_settings )
{
   memory_dir dir;
   memory_dir other;
   const auto target = migrated_fixture( dir, "moveit-script-1" );
   const auto source = make_fixture( other, "moveit-script-1" );
   {
      db d( source );
      d.exec( "UPDATE experiments SET date = '2021-11-30T10:00:00.000000' WHERE id = 2" );   // another run of the same benchmark
   }
   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( r.experiments, 1u );
   EXPECT_EQ( r.planners_shared, 2u );
   EXPECT_EQ( r.planners_added, 0u );
   db d( target, true );
   EXPECT_EQ( d.count( "SELECT count(*) FROM plannerConfigs" ), 2 );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), 8 );
}

TEST( merge_databases, enum_values_the_target_lacks_are_added )
{
   memory_dir dir;
   const auto target = migrated_fixture( dir, "ompl-0.14" );   // 8 status values
   const auto source = make_fixture( dir, "ompl-1.x" );         // 9
   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( r.enums_added, 1u );
   db d( target, true );
   EXPECT_EQ( d.one( "SELECT description FROM enums WHERE name = 'status' AND value = 8" ), "t:Unknown status" );
}

TEST( merge_databases, into_a_new_file )
{
   memory_dir dir;
   const auto source = make_fixture( dir, "moveit-legacy" );
   const auto target = dir / "new.db";
   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( r.runs, 8u );
   EXPECT_EQ( m::detect_file( target.string() ).kind, m::layout::benchlog );
   expect_planner_arena_reads( target );
}

TEST( merge_databases, a_target_in_an_old_layout_is_migrated_first )
{
   memory_dir dir;
   const auto target = make_fixture( dir, "ompl-1.x" );
   const auto source = make_fixture( dir, "moveit-script-1" );
   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( r.runs, 4u );
   ASSERT_FALSE( r.notes.empty() );
   EXPECT_NE( r.notes[ 0 ].find( "migrated first" ), std::string::npos );
   expect_planner_arena_reads( target );
}

TEST( merge_databases, a_failing_merge_leaves_the_target_untouched )
{
   memory_dir dir;
   const auto target = migrated_fixture( dir, "ompl-1.x" );
   const std::string original = read_bytes( target );
   // A source that is not a database, one of an unknown layout, one that is missing.
   const auto text = dir / "text.db";
   write_bytes( text, "not a database at all, just text\n" );
   const auto unknown = dir / "unknown.db";
   {
      db d( unknown );
      d.exec( "CREATE TABLE t (x)" );
   }
   for( const auto& bad : { text, unknown, dir / "missing.db" } ) {
      SCOPED_TRACE( bad.string() );
      EXPECT_THROW( m::merge_database_file( target.string(), bad.string() ), m::error );
      EXPECT_EQ( read_bytes( target ), original );
   }
   // The target full half way: nothing of the source stays. A source of 3072
   // runs needs new pages, and the target has no free ones.
   const auto source = make_fixture( dir, "ompl-pre-1.0" );
   {
      db s( source );
      for( int i = 0; i < 10; ++i ) {
         s.exec( "INSERT INTO runs (experimentid, plannerid, best_cost, memory, solved, status, time) SELECT experimentid, plannerid, best_cost, memory, solved, status, time FROM runs" );
      }
   }
   {
      db t( target );
      t.exec( "VACUUM" );
   }
   const std::string vacuumed = read_bytes( target );
   {
      db t( target );
      t.exec( "PRAGMA max_page_count = 1" );
      try {
         m::merge_database( t.get(), source.string() );
         FAIL() << "no error";
      }
      catch( const m::error& e ) {
         EXPECT_EQ( e.error_reason(), m::error::reason::io );
         EXPECT_NE( std::string( e.what() ).find( "nothing of it was merged" ), std::string::npos ) << e.what();
      }
   }
   EXPECT_EQ( read_bytes( target ), vacuumed );
   // A new target that fails is not left behind.
   EXPECT_THROW( m::merge_database_file( ( dir / "new.db" ).string(), text.string() ), m::error );
   EXPECT_FALSE( fs::exists( dir / "new.db" ) );
}

TEST( merge_databases, merged_log_hashes_come_along )
{
   memory_dir dir;
   const auto source = dir / "source.db";
   {
      benchlog::sqlite::connection c( source.string() );
      benchlog::sqlite::backend b( c );
      b.begin();
      b.ensure_schema();
      b.commit();
      const auto s = benchlog::storage::merge_logs( b, { ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string() } );
      ASSERT_EQ( s.merged, 1u );
   }
   const auto target = dir / "target.db";
   const m::merge_report r = m::merge_database_file( target.string(), source.string() );
   EXPECT_EQ( r.runs, 4u );
   // The log itself is now recognised as merged into the target.
   benchlog::sqlite::connection c( target.string() );
   benchlog::sqlite::backend b( c );
   const auto s = benchlog::storage::merge_logs( b, { ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string() } );
   EXPECT_EQ( s.duplicates, 1u );
   EXPECT_EQ( s.merged, 0u );
}

// A log merges into every migrated database, fixtures and corpus alike.
void expect_log_merges( const fs::path& path )
{
   SCOPED_TRACE( path.string() );
   long long runs_before = 0;
   {
      db d( path, true );
      runs_before = d.count( "SELECT count(*) FROM runs" );
   }
   {
      benchlog::sqlite::connection c( path.string() );
      benchlog::sqlite::backend b( c );
      const auto s = benchlog::storage::merge_logs( b, { ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string(), ( fixtures_dir() / "valid" / "moveit2.log" ).string() } );
      EXPECT_EQ( s.merged, 2u );
      EXPECT_FALSE( s.database_failed ) << s.database_error;
   }
   db d( path, true );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), runs_before + 8 );
   EXPECT_EQ( d.count( "PRAGMA user_version" ), m::current_version() );
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::benchlog );
   expect_planner_arena_reads( path );
}

TEST( merge_logs_into_migrated, every_fixture_layout )
{
   for( const auto& fixture : fixture_names() ) {
      memory_dir dir;
      expect_log_merges( migrated_fixture( dir, fixture ) );
   }
}

TEST( merge_logs_into_migrated, every_public_database )
{
   const auto files = public_databases();
   if( files.empty() ) {
      GTEST_SKIP() << "no corpus";
   }
   for( const auto& source : files ) {
      memory_dir dir;
      const auto path = dir / source.filename().string();
      fs::copy_file( source, path );
      fs::permissions( path, fs::perms::owner_read | fs::perms::owner_write );
      m::migrate_file( path.string() );
      expect_log_merges( path );
   }
}

TEST( merge_databases, every_public_database_into_one )
{
   const auto files = public_databases();
   if( files.empty() ) {
      GTEST_SKIP() << "no corpus";
   }
   memory_dir dir;
   const auto target = dir / "all.db";
   std::size_t runs = 0;
   for( const auto& source : files ) {
      const m::merge_report r = m::merge_database_file( target.string(), source.string() );
      runs += r.runs;
   }
   db d( target, true );
   EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), static_cast< long long >( runs ) );
   expect_planner_arena_reads( target );
   // Again: every experiment is already there.
   const std::string bytes = read_bytes( target );
   for( const auto& source : files ) {
      EXPECT_EQ( m::merge_database_file( target.string(), source.string() ).runs, 0u );
   }
   EXPECT_EQ( read_bytes( target ), bytes );
}

}  // namespace
}  // namespace benchlog::test
