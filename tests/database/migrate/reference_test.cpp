// Differential tests against Debian's ompl_benchmark_statistics: its database of
// some logs, turned by SQL into each older layout, migrates back to that same
// database (with the documented differences), and equals what benchlog merge
// builds from the same logs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "benchlog/migrate.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "db_util.hpp"

namespace benchlog::test {
namespace {

namespace m = benchlog::migrate;

const fs::path reference_script = "/usr/bin/ompl_benchmark_statistics";

// The reference's database of the logs, or an empty path when it cannot run.
fs::path reference_database( const memory_dir& dir, const std::string& name, const std::vector< std::string >& logs )
{
   const auto path = dir / ( name + ".db" );
   std::vector< std::string > argv = { "/usr/bin/python3", reference_script.string(), "-d", path.string() };
   for( const auto& l : logs ) {
      argv.push_back( ( fixtures_dir() / "valid" / l ).string() );
   }
   if( run( argv ).status != 0 || !fs::exists( path ) ) {
      return {};
   }
   return path;
}

// --- the older layouts, made from a current one -----------------------------

void rebuild_experiments( db& d, const std::vector< std::string >& keep, const std::string& id_clause, const std::string& seed_type )
{
   std::string columns = "id INTEGER PRIMARY KEY " + id_clause + " AUTOINCREMENT";
   std::string names = "id";
   for( const auto& [ name, type ] : d.columns( "experiments" ) ) {
      if( name == "id" || std::find( keep.begin(), keep.end(), name ) == keep.end() ) {
         continue;
      }
      columns += ", " + quoted( name ) + " " + ( name == "seed" ? seed_type : type );
      names += ", " + quoted( name );
   }
   d.exec( "CREATE TABLE old_experiments (" + columns + ")" );
   d.exec( "INSERT INTO old_experiments (" + names + ") SELECT " + names + " FROM experiments" );
   d.exec( "DROP TABLE experiments" );
   d.exec( "ALTER TABLE old_experiments RENAME TO experiments" );
}

void drop_views( db& d )
{
   for( const auto& v : d.rows( "SELECT name FROM sqlite_master WHERE type = 'view'" ) ) {
      d.exec( "DROP VIEW " + quoted( v[ 0 ].substr( 2 ) ) );
   }
}

std::vector< std::string > all_experiment_columns( db& d, const std::vector< std::string >& without )
{
   std::vector< std::string > out;
   for( const auto& c : d.column_names( "experiments" ) ) {
      if( std::find( without.begin(), without.end(), c ) == without.end() ) {
         out.push_back( c );
      }
   }
   return out;
}

// One table per planner name, as OMPL's reader before 2014 (with runid and
// progress tables) or MoveIt's legacy reader (neither) kept them.
void split_per_planner( db& d, bool moveit_legacy )
{
   drop_views( d );
   const std::string config = moveit_legacy ? "known_planner_configs" : "planner_configs";
   d.exec( "CREATE TABLE " + config + " (id INTEGER PRIMARY KEY AUTOINCREMENT, planner_name VARCHAR(512) NOT NULL, settings TEXT)" );
   d.exec( "INSERT INTO " + config + " SELECT id, name, settings FROM plannerConfigs" );
   const auto run_columns = d.columns( "runs" );
   const auto progress_columns = d.columns( "progress" );
   d.exec( "CREATE TEMP TABLE planner_runs AS SELECT r.id AS id, p.name AS planner, row_number() OVER (PARTITION BY p.name ORDER BY r.id) AS runid FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid" );
   for( const auto& p : d.rows( "SELECT name FROM plannerConfigs GROUP BY name ORDER BY min(id)" ) ) {
      const std::string planner = p[ 0 ].substr( 2 );
      const std::string table = quoted( "planner_" + planner );
      std::string columns = moveit_legacy ? "experimentid INTEGER, plannerid INTEGER" : "runid INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER";
      std::string names = moveit_legacy ? "experimentid, plannerid" : "runid, experimentid, plannerid";
      std::string values = moveit_legacy ? "r.experimentid, r.plannerid" : "m.runid, r.experimentid, r.plannerid";
      for( std::size_t i = 3; i < run_columns.size(); ++i ) {
         columns += ", " + quoted( run_columns[ i ].first ) + " " + run_columns[ i ].second;
         names += ", " + quoted( run_columns[ i ].first );
         values += ", r." + quoted( run_columns[ i ].first );
      }
      d.exec( "CREATE TABLE " + table + " (" + columns + ")" );
      d.exec( "INSERT INTO " + table + " (" + names + ") SELECT " + values + " FROM runs r JOIN temp.planner_runs m ON m.id = r.id WHERE m.planner = " + "'" + planner + "' ORDER BY r.id" );
      if( !moveit_legacy ) {
         std::string pcolumns = "runid INTEGER";
         std::string pvalues = "m.runid";
         for( std::size_t i = 1; i < progress_columns.size(); ++i ) {
            pcolumns += ", " + quoted( progress_columns[ i ].first ) + " " + progress_columns[ i ].second;
            pvalues += ", p." + quoted( progress_columns[ i ].first );
         }
         d.exec( "CREATE TABLE " + quoted( planner + "_planner_progress" ) + " (" + pcolumns + ")" );
         d.exec( "INSERT INTO " + quoted( planner + "_planner_progress" ) + " SELECT " + pvalues + " FROM progress p JOIN temp.planner_runs m ON m.id = p.runid WHERE m.planner = '" + planner + "' ORDER BY p.rowid" );
      }
   }
   d.exec( "DROP TABLE progress; DROP TABLE runs; DROP TABLE plannerConfigs; DROP TABLE temp.planner_runs" );
   if( moveit_legacy ) {
      d.exec( "DROP TABLE enums" );
      rebuild_experiments( d, { "name", "totaltime", "timelimit", "hostname", "date", "setup" }, "", "" );
   }
   else {
      rebuild_experiments( d, all_experiment_columns( d, { "version", "cpuinfo" } ), "", "INTEGER" );
   }
}

// --- comparison -------------------------------------------------------------

// Runs as sorted text rows of (experimentid, plannerid, column=value...), progress
// rows with their run's text in place of its id: equal content whatever the ids.
std::vector< std::string > canonical_runs( db& d, std::map< std::string, std::string >* text_of_id = nullptr )
{
   const auto columns = d.columns( "runs" );
   std::vector< std::string > out;
   for( const auto& r : d.rows( "SELECT * FROM runs ORDER BY id" ) ) {
      std::vector< std::string > cells;
      for( std::size_t i = 3; i < r.size(); ++i ) {
         cells.push_back( columns[ i ].first + "=" + r[ i ] );
      }
      std::sort( cells.begin(), cells.end() );
      std::string text = r[ 1 ] + " " + r[ 2 ];
      for( const auto& c : cells ) {
         text += " " + c;
      }
      if( text_of_id != nullptr ) {
         ( *text_of_id )[ r[ 0 ] ] = text;
      }
      out.push_back( text );
   }
   std::sort( out.begin(), out.end() );
   return out;
}

std::vector< std::string > canonical_progress( db& d )
{
   std::map< std::string, std::string > runs;
   canonical_runs( d, &runs );
   const auto columns = d.columns( "progress" );
   std::vector< std::string > out;
   for( const auto& r : d.rows( "SELECT * FROM progress" ) ) {
      std::string text = runs[ r[ 0 ] ];
      for( std::size_t i = 1; i < r.size(); ++i ) {
         text += " | " + columns[ i ].first + "=" + r[ i ];
      }
      out.push_back( text );
   }
   std::sort( out.begin(), out.end() );
   return out;
}

std::vector< std::vector< std::string > > experiments_without( db& d, const std::vector< std::string >& columns_left_out )
{
   std::string names;
   for( const auto& c : all_experiment_columns( d, columns_left_out ) ) {
      names += ( names.empty() ? "" : ", " ) + quoted( c );
   }
   return d.rows( "SELECT " + names + " FROM experiments ORDER BY id" );
}

class against_reference : public ::testing::Test {
protected:
   // The reference runs once for the suite (it takes seconds to start).
   static void SetUpTestSuite()
   {
      if( !fs::exists( reference_script ) || run( { "/usr/bin/python3", "-c", "import sqlite3" } ).status != 0 ) {
         return;
      }
      s_dir = new memory_dir;
      s_reference = reference_database( *s_dir, "reference", { "ompl-1.6-two-planners.log", "ompl-0.14-progress.log", "ompl-2.0.log" } );
   }
   static void TearDownTestSuite()
   {
      delete s_dir;
      s_dir = nullptr;
   }
   void SetUp() override
   {
      if( s_dir == nullptr ) {
         GTEST_SKIP() << "no " << reference_script;
      }
      ASSERT_FALSE( s_reference.empty() ) << "ompl_benchmark_statistics failed";
      m_reference = s_reference;
   }

   fs::path copy_of_reference( const std::string& name )
   {
      const auto path = m_dir / ( name + ".db" );
      fs::copy_file( m_reference, path, fs::copy_options::overwrite_existing );
      return path;
   }

   static inline memory_dir* s_dir = nullptr;
   static inline fs::path s_reference;
   memory_dir m_dir;
   fs::path m_reference;
};

TEST_F( against_reference, its_own_database_only_gets_stamped )
{
   const auto path = copy_of_reference( "stamped" );
   db before( m_reference, true );
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::ompl_reference );
   const m::report r = m::migrate_file( path.string() );
   ASSERT_EQ( r.steps.size(), 1u );
   EXPECT_EQ( r.steps[ 0 ].number, 5 );
   db after( path, true );
   for( const char* table : { "experiments", "plannerConfigs", "enums", "runs", "progress" } ) {
      EXPECT_EQ( after.rows( std::string( "SELECT * FROM " ) + table + " ORDER BY 1, 2" ), before.rows( std::string( "SELECT * FROM " ) + table + " ORDER BY 1, 2" ) ) << table;
      EXPECT_EQ( after.one( std::string( "SELECT sql FROM sqlite_master WHERE name = '" ) + table + "'" ), before.one( std::string( "SELECT sql FROM sqlite_master WHERE name = '" ) + table + "'" ) ) << table;
   }
   EXPECT_EQ( after.rows( "SELECT * FROM bestPlannerConfigs" ), before.rows( "SELECT * FROM bestPlannerConfigs" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM bestPlannerConfigsPerExperiment" ), before.rows( "SELECT * FROM bestPlannerConfigsPerExperiment" ) );
}

TEST_F( against_reference, ompl_1_x_layout_migrates_back_to_it )
{
   const auto path = copy_of_reference( "ompl-1.x" );
   {
      db d( path );
      drop_views( d );
      rebuild_experiments( d, all_experiment_columns( d, {} ), "", "INTEGER" );
   }
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::ompl_1_x );
   m::migrate_file( path.string() );
   db before( m_reference, true );
   db after( path, true );
   // Everything equal, the seeds text again (but for one beyond 2^63, which the
   // downgrade to INTEGER made a REAL: no 1.x reader could store it, int() overflowed).
   EXPECT_EQ( after.columns( "experiments" ), before.columns( "experiments" ) );
   EXPECT_EQ( experiments_without( after, { "seed" } ), experiments_without( before, { "seed" } ) );
   EXPECT_EQ( after.rows( "SELECT id, seed FROM experiments WHERE length(seed) < 19 ORDER BY id" ), before.rows( "SELECT id, seed FROM experiments WHERE length(seed) < 19 ORDER BY id" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM runs ORDER BY id" ), before.rows( "SELECT * FROM runs ORDER BY id" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM progress ORDER BY runid, time" ), before.rows( "SELECT * FROM progress ORDER BY runid, time" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM bestPlannerConfigs" ), before.rows( "SELECT * FROM bestPlannerConfigs" ) );
   expect_planner_arena_reads( path );
}

TEST_F( against_reference, pre_1_0_layout_migrates_back_to_it_without_version_and_cpuinfo )
{
   const auto path = copy_of_reference( "ompl-pre-1.0" );
   {
      db d( path );
      drop_views( d );
      rebuild_experiments( d, all_experiment_columns( d, { "version", "cpuinfo" } ), "", "INTEGER" );
   }
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::ompl_pre_1_0 );
   m::migrate_file( path.string() );
   db before( m_reference, true );
   db after( path, true );
   EXPECT_EQ( after.columns( "experiments" ), before.columns( "experiments" ) );
   EXPECT_EQ( experiments_without( after, { "version", "cpuinfo", "seed" } ), experiments_without( before, { "version", "cpuinfo", "seed" } ) );
   EXPECT_EQ( after.count( "SELECT count(*) FROM experiments WHERE version = 'OMPL 0.0.0' AND cpuinfo IS NULL" ), after.count( "SELECT count(*) FROM experiments" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM runs ORDER BY id" ), before.rows( "SELECT * FROM runs ORDER BY id" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM progress ORDER BY runid, time" ), before.rows( "SELECT * FROM progress ORDER BY runid, time" ) );
}

TEST_F( against_reference, ompl_per_planner_tables_migrate_back_to_it )
{
   const auto path = copy_of_reference( "ompl-per-planner" );
   {
      db d( path );
      split_per_planner( d, false );
   }
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::ompl_per_planner );
   m::migrate_file( path.string() );
   db before( m_reference, true );
   db after( path, true );
   EXPECT_EQ( canonical_runs( after ), canonical_runs( before ) );
   EXPECT_EQ( canonical_progress( after ), canonical_progress( before ) );
   EXPECT_EQ( after.rows( "SELECT * FROM plannerConfigs ORDER BY id" ), before.rows( "SELECT * FROM plannerConfigs ORDER BY id" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM enums ORDER BY name, value" ), before.rows( "SELECT * FROM enums ORDER BY name, value" ) );
   EXPECT_EQ( experiments_without( after, { "version", "cpuinfo", "seed" } ), experiments_without( before, { "version", "cpuinfo", "seed" } ) );
   // Here the reference numbered the runs in the same order.
   EXPECT_EQ( after.rows( "SELECT id, experimentid, plannerid FROM runs ORDER BY id" ), before.rows( "SELECT id, experimentid, plannerid FROM runs ORDER BY id" ) );
   expect_planner_arena_reads( path );
}

TEST_F( against_reference, moveit_legacy_tables_migrate_back_to_it )
{
   const auto path = copy_of_reference( "moveit-legacy" );
   {
      db d( path );
      split_per_planner( d, true );
   }
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::moveit_legacy );
   m::migrate_file( path.string() );
   db before( m_reference, true );
   db after( path, true );
   EXPECT_EQ( canonical_runs( after ), canonical_runs( before ) );
   EXPECT_EQ( after.rows( "SELECT * FROM plannerConfigs ORDER BY id" ), before.rows( "SELECT * FROM plannerConfigs ORDER BY id" ) );
   EXPECT_EQ( after.rows( "SELECT id, name, totaltime, timelimit, hostname, date, setup FROM experiments ORDER BY id" ), before.rows( "SELECT id, name, totaltime, timelimit, hostname, date, setup FROM experiments ORDER BY id" ) );
   // What --moveit stores for what the legacy layout never had.
   EXPECT_EQ( after.count( "SELECT count(*) FROM experiments WHERE memorylimit = 0 AND runcount = -1 AND version = 'OMPL 0.0.0' AND cpuinfo IS NULL AND seed = '0'" ), after.count( "SELECT count(*) FROM experiments" ) );
   expect_planner_arena_reads( path );
}

TEST_F( against_reference, moveit_script_layout_migrates_back_to_it_with_booleans_fixed )
{
   memory_dir dir;
   const auto reference = reference_database( dir, "moveit", { "moveit2.log", "moveit1-1.1.log" } );
   ASSERT_FALSE( reference.empty() );
   const auto path = dir / "moveit-script.db";
   fs::copy_file( reference, path );
   {
      db d( path );
      EXPECT_GT( d.count( "SELECT count(*) FROM runs WHERE typeof(solved) = 'text'" ), 0 );   // the reference keeps MoveIt 2's true/false
      drop_views( d );
      rebuild_experiments( d, all_experiment_columns( d, {} ), "ON CONFLICT REPLACE", "INTEGER" );
      // MoveIt's all_experiments: a copy of every run (here appended, not interleaved).
      d.exec( "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup) SELECT 'all_experiments', sum(totaltime), max(totaltime), max(totaltime), sum(runcount), min(version), min(hostname), 'None', min(date), 0, min(setup) FROM experiments" );
      const auto columns = d.column_names( "runs" );
      std::string names;
      for( std::size_t i = 2; i < columns.size(); ++i ) {
         names += ", " + quoted( columns[ i ] );
      }
      d.exec( "INSERT INTO runs (experimentid" + names + ") SELECT (SELECT max(id) FROM experiments)" + names + " FROM runs ORDER BY id" );
   }
   EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::moveit_script );
   m::migrate_file( path.string() );
   db before( reference, true );
   db after( path, true );
   const auto columns = before.column_names( "runs" );
   std::string select;
   for( const auto& c : columns ) {
      const bool boolean = before.one( "SELECT type FROM pragma_table_info('runs') WHERE name = '" + c + "'" ) == "t:BOOLEAN";
      select += std::string( select.empty() ? "" : ", " ) + ( boolean ? "CASE " + quoted( c ) + " WHEN 'true' THEN 1 WHEN 'false' THEN 0 ELSE " + quoted( c ) + " END" : quoted( c ) );
   }
   EXPECT_EQ( after.rows( "SELECT * FROM runs ORDER BY id" ), before.rows( "SELECT " + select + " FROM runs ORDER BY id" ) );
   EXPECT_EQ( after.rows( "SELECT * FROM experiments ORDER BY id" ), before.rows( "SELECT * FROM experiments ORDER BY id" ) );
   expect_planner_arena_reads( path );
}

TEST_F( against_reference, a_migrated_database_holds_what_benchlog_merge_writes )
{
   // benchlog merge of the same logs: the same planners, runs and progress
   // (its experiment names and hosts are whole, the reference keeps their last word).
   const auto merged = m_dir / "merged.db";
   {
      benchlog::sqlite::connection c( merged.string() );
      benchlog::sqlite::backend b( c );
      b.begin();
      b.ensure_schema();
      b.commit();
      const auto s = benchlog::storage::merge_logs( b, { ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string(), ( fixtures_dir() / "valid" / "ompl-0.14-progress.log" ).string(), ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string() } );
      ASSERT_EQ( s.merged, 3u );
   }
   const auto path = copy_of_reference( "compared" );
   {
      db d( path );
      split_per_planner( d, false );
   }
   m::migrate_file( path.string() );
   db a( path, true );
   db b( merged, true );
   EXPECT_EQ( canonical_runs( a ), canonical_runs( b ) );
   EXPECT_EQ( canonical_progress( a ), canonical_progress( b ) );
   EXPECT_EQ( a.rows( "SELECT * FROM plannerConfigs ORDER BY id" ), b.rows( "SELECT * FROM plannerConfigs ORDER BY id" ) );
   EXPECT_EQ( a.rows( "SELECT * FROM enums ORDER BY name, value" ), b.rows( "SELECT * FROM enums ORDER BY name, value" ) );
}

}  // namespace
}  // namespace benchlog::test
