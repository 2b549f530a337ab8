// Every deliberate fix of spec/database.md ("Deliberate fixes"), one test each,
// and the hostile names: what the reference stores (where it reads the log) and
// what benchlog stores instead.
#include <gtest/gtest.h>

#include "benchlog/sqlite.hpp"
#include "support.hpp"

namespace benchlog::test {

namespace {

std::string replace( std::string text, const std::string& from, const std::string& to )
{
   const std::size_t at = text.find( from );
   EXPECT_NE( at, std::string::npos ) << "'" << from << "' not in the template";
   if( at != std::string::npos ) {
      text.replace( at, from.size(), to );
   }
   return text;
}

std::string two_planners()
{
   return read_file( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" );
}

// Writes `text` as a log, merges it into `db`; returns the merge's result.
process_result merge_text( const temp_dir& dir, const std::string& name, const std::string& text, const fs::path& db )
{
   write_file( dir / name, text );
   return merge( { "-d", db.string(), ( dir / name ).string() } );
}

cell value_of( const fs::path& db, const std::string& sql )
{
   const auto rows = database( db ).query( sql );
   return rows.empty() || rows.front().empty() ? cell{} : rows.front().front();
}

TEST( fixes, names_with_spaces_are_stored_whole )
{
   temp_dir dir;
   std::string log = replace( two_planners(), "Experiment base", "Experiment my wall  experiment " );
   log = replace( log, "Running on lab-pc", "Running on lab pc 2" );
   const process_result r = merge_text( dir, "spaces.log", log, dir / "ours.db" );
   ASSERT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT name FROM experiments" ).text, "my wall  experiment" );
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT hostname FROM experiments" ).text, "lab pc 2" );
   if( have_reference() ) {
      ASSERT_EQ( reference( dir / "ref.db", { dir / "spaces.log" } ).status, 0 );
      EXPECT_EQ( value_of( dir / "ref.db", "SELECT name FROM experiments" ).text, "experiment" );
      EXPECT_EQ( value_of( dir / "ref.db", "SELECT hostname FROM experiments" ).text, "2" );
      const comparison c = compare( dir / "ours.db", dir / "ref.db" );
      EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
      EXPECT_EQ( c.fixes.at( fix::whole_name ), 2u );
   }
}

TEST( fixes, goal_names_with_spaces_are_stored_whole )
{
   temp_dir dir;
   const std::string log = replace( read_file( fixtures_dir() / "valid" / "moveit-legacy-l1.log" ), "Goal name kitchen.cabinet1_1", "Goal name Motion Plan Request 2" );
   const process_result r = merge_text( dir, "goal.log", log, dir / "ours.db" );
   ASSERT_EQ( r.status, 0 ) << r.err;
   // Detected as legacy MoveIt: stored as the reference's --moveit stores it, but whole.
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT setup FROM experiments" ).text, "Motion Plan Request 2" );
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT seed FROM experiments" ).text, "0" );
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT typeof(memorylimit) || ' ' || memorylimit FROM experiments" ).text, "real 0.0" );
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT cpuinfo FROM experiments" ).type, SQLITE_NULL );
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT version FROM experiments" ).text, "OMPL 0.0.0" );
   if( have_reference() ) {
      ASSERT_EQ( reference( dir / "ref.db", { dir / "goal.log" }, true ).status, 0 );
      EXPECT_EQ( value_of( dir / "ref.db", "SELECT setup FROM experiments" ).text, "2" );
      const comparison c = compare( dir / "ours.db", dir / "ref.db" );
      EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
      EXPECT_EQ( c.fixes.at( fix::whole_name ), 1u );
   }
}

TEST( fixes, boolean_words_are_stored_as_integers )
{
   temp_dir dir;
   const fs::path log = fixtures_dir() / "valid" / "moveit2.log";
   const process_result r = merge( { "-d", ( dir / "ours.db" ).string(), log.string() } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   const auto rows = database( dir / "ours.db" ).query( "SELECT typeof(solved), solved, typeof(final_path_correct) FROM runs ORDER BY id" );
   ASSERT_EQ( rows.size(), 4u );
   for( const auto& row : rows ) {
      EXPECT_EQ( row[ 0 ].text, "integer" );
      EXPECT_TRUE( row[ 2 ].text == "integer" || row[ 2 ].text == "null" ) << row[ 2 ].text;
   }
   EXPECT_EQ( rows[ 0 ][ 1 ].i, 1 );
   EXPECT_EQ( rows[ 1 ][ 1 ].i, 0 );
   // So the success rates are right (the reference's view reads 0% for all-true data).
   EXPECT_GT( value_of( dir / "ours.db", "SELECT max(avg_solved) FROM bestPlannerConfigs" ).r, 0.4 );
   if( have_reference() ) {
      ASSERT_EQ( reference( dir / "ref.db", { log } ).status, 0 );
      EXPECT_EQ( value_of( dir / "ref.db", "SELECT typeof(solved) FROM runs LIMIT 1" ).text, "text" );
      const comparison c = compare( dir / "ours.db", dir / "ref.db" );
      EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
      EXPECT_EQ( c.fixes.at( fix::boolean_words ), 7u );
   }
}

TEST( fixes, nonfinite_spellings_are_null )
{
   temp_dir dir;
   // memory REAL, solution length REAL; and a TEXT-typed property keeps its text.
   std::string log = replace( two_planners(), "36; 10.3398; 1.94679; 1; 6; 0.000281312; ", "36; -nan; -inf; 1; 6; nan; " );
   log = replace( log, "31; 10.3398; 1.93; 1; 6; 0.000192999; ", "31; NaN; Infinity; 1; 6; inf; " );
   const process_result r = merge_text( dir, "nonfinite.log", log, dir / "ours.db" );
   ASSERT_EQ( r.status, 0 ) << r.err;
   const auto rows = database( dir / "ours.db" ).query( "SELECT typeof(memory), typeof(solution_length), typeof(time) FROM runs WHERE plannerid = 1 ORDER BY id" );
   ASSERT_EQ( rows.size(), 2u );
   for( const auto& row : rows ) {
      for( const auto& v : row ) {
         EXPECT_EQ( v.text, "null" );
      }
   }
   if( have_reference() ) {
      ASSERT_EQ( reference( dir / "ref.db", { dir / "nonfinite.log" } ).status, 0 );
      EXPECT_EQ( value_of( dir / "ref.db", "SELECT memory FROM runs WHERE id = 1" ).text, "-nan" );
      const comparison c = compare( dir / "ours.db", dir / "ref.db" );
      EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
      EXPECT_EQ( c.fixes.at( fix::nonfinite ), 4u );   // nan and inf are NULL in both
   }
}

TEST( fixes, comma_decimals_become_numbers_with_a_warning )
{
   temp_dir dir;
   const fs::path log = fixtures_dir() / "valid" / "edge-comma-decimal.log";
   const process_result r = merge( { "-d", ( dir / "ours.db" ).string(), log.string() } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   EXPECT_NE( r.err.find( "warning:" ), std::string::npos ) << r.err;
   EXPECT_NE( r.err.find( "[W408]" ), std::string::npos ) << r.err;
   const auto rows = database( dir / "ours.db" ).query( "SELECT typeof(memory), memory, typeof(solution_length), solution_length FROM runs ORDER BY id LIMIT 1" );
   ASSERT_EQ( rows.size(), 1u );
   EXPECT_EQ( rows[ 0 ][ 0 ].text, "real" );
   EXPECT_DOUBLE_EQ( rows[ 0 ][ 1 ].r, 10.3398 );
   EXPECT_DOUBLE_EQ( rows[ 0 ][ 3 ].r, 1.94679 );
   if( have_reference() ) {
      ASSERT_EQ( reference( dir / "ref.db", { log } ).status, 0 );
      EXPECT_EQ( value_of( dir / "ref.db", "SELECT memory FROM runs WHERE id = 1" ).text, "10,3398" );
      const comparison c = compare( dir / "ours.db", dir / "ref.db" );
      EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
      EXPECT_GE( c.fixes.at( fix::comma_decimal ), 6u );
   }
}

TEST( fixes, enum_values_a_later_log_adds_are_stored )
{
   temp_dir dir;
   // A 1.5-era log with 9 status values, then a 1.6 log with 10.
   const std::string ten = two_planners();
   const std::string nine = replace( replace( ten, "|Unknown status|Unknown status\n", "|Unknown status\n" ), "Experiment base", "Experiment nine" );
   write_file( dir / "nine.log", nine );
   write_file( dir / "ten.log", ten );
   const process_result r = merge( { "-d", ( dir / "ours.db" ).string(), ( dir / "nine.log" ).string(), ( dir / "ten.log" ).string() } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( database( dir / "ours.db" ).scalar( "SELECT count(*) FROM enums WHERE name = 'status'" ), 10 );
   EXPECT_EQ( value_of( dir / "ours.db", "SELECT description FROM enums WHERE name = 'status' AND value = 9" ).text, "Unknown status" );
   if( have_reference() ) {
      ASSERT_EQ( reference( dir / "ref.db", { dir / "nine.log", dir / "ten.log" } ).status, 0 );
      EXPECT_EQ( database( dir / "ref.db" ).scalar( "SELECT count(*) FROM enums" ), 9 );
      const comparison c = compare( dir / "ours.db", dir / "ref.db" );
      EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
      EXPECT_EQ( c.fixes.at( fix::later_enum_values ), 1u );
   }
}

TEST( fixes, logs_the_reference_cannot_read_are_merged )
{
   temp_dir dir;
   const fs::path start = fixtures_dir() / "valid" / "moveit-legacy-start.log";
   const fs::path l0 = fixtures_dir() / "valid" / "moveit-legacy-l0.log";
   const fs::path suite = fixtures_dir() / "valid" / "moveit-benchmark-suite-2021.log";
   for( const auto& log : { start, l0, suite } ) {
      if( have_reference() ) {
         EXPECT_NE( reference( dir / "ref.db", { log } ).status, 0 ) << log;
         fs::remove( dir / "ref.db" );
         EXPECT_NE( reference( dir / "ref.db", { log }, true ).status, 0 ) << log;
         fs::remove( dir / "ref.db" );
      }
   }
   const process_result r = merge( { "-d", ( dir / "ours.db" ).string(), start.string(), l0.string(), suite.string() } );
   ASSERT_EQ( r.status, 0 ) << r.err;
   const database db( dir / "ours.db" );
   EXPECT_EQ( db.scalar( "SELECT count(*) FROM experiments" ), 3 );
   // The start state of the benninge fork in its own column, the goal as the setup.
   EXPECT_EQ( db.query( "SELECT start_name, setup FROM experiments WHERE id = 1" )[ 0 ][ 0 ].text, "pr2_tunnel_29" );
   EXPECT_EQ( db.query( "SELECT start_name, setup FROM experiments WHERE id = 1" )[ 0 ][ 1 ].text, "Motion Plan Request 0" );
   // L0: its setup block, MoveIt's conventions for what it lacks.
   EXPECT_NE( db.query( "SELECT setup FROM experiments WHERE id = 2" )[ 0 ][ 0 ].text.find( "group_name: right_arm" ), std::string::npos );
   EXPECT_EQ( db.query( "SELECT seed FROM experiments WHERE id = 2" )[ 0 ][ 0 ].text, "0" );
   // moveit_benchmark_suite lists time and success twice: one column each, the first cell kept.
   EXPECT_EQ( db.scalar( "SELECT count(*) FROM runs WHERE experimentid = 3" ), 2 );
   EXPECT_EQ( db.query( "SELECT time FROM runs WHERE experimentid = 3 ORDER BY id" )[ 0 ][ 0 ].r, 0.0412 );
   EXPECT_EQ( db.query( "SELECT version FROM experiments WHERE id = 3" )[ 0 ][ 0 ].text, "MoveIt! 1.1.5" );
}

TEST( fixes, hostile_names_change_nothing_but_their_quoted_column )
{
   temp_dir dir;
   const fs::path db = dir / "ours.db";
   // Run properties cannot hold ';' (it starts the rows), experiment properties can.
   std::string log = replace( two_planners(), "6 properties for each run\ngraph states INTEGER\n", "8 properties for each run\nx CHECK(0)\na\"b REAL\ngraph states INTEGER\n" );
   log = replace( log, "36; 10.3398;", "1; 2.5; 36; 10.3398;" );
   log = replace( log, "31; 10.3398;", "0; 3.5; 31; 10.3398;" );
   log = replace( log, "2 experiment properties\n", "3 experiment properties\ntime REAL); DROP TABLE experiments; -- REAL = 1\n" );
   const process_result r = merge_text( dir, "hostile.log", log, db );
   ASSERT_EQ( r.status, 0 ) << r.err;
   {
      const database d( db );
      EXPECT_EQ( d.query( "PRAGMA integrity_check" )[ 0 ][ 0 ].text, "ok" );
      const table runs = d.read( "runs" );
      ASSERT_GE( runs.columns.size(), 5u );
      EXPECT_EQ( runs.columns[ 3 ].name, "x" );
      EXPECT_EQ( runs.columns[ 3 ].type, "NUMERIC" );   // CHECK(0) is no type: never reaches the schema
      EXPECT_EQ( runs.columns[ 4 ].name, "a\"b" );
      EXPECT_EQ( runs.columns[ 4 ].type, "REAL" );
      const table experiments = d.read( "experiments" );
      // The reference's name rule (words run together), one quoted column.
      EXPECT_EQ( std::count_if( experiments.columns.begin(), experiments.columns.end(), []( const column& c ) { return c.name == "timeREAL);DROPTABLEexperiments;__" && c.type == "REAL"; } ), 1 );
      EXPECT_EQ( experiments.columns.size(), 15u );
      EXPECT_EQ( d.scalar( "SELECT count(*) FROM sqlite_master WHERE sql LIKE '%CHECK%'" ), 0 );
   }
   // As a run property the second name cannot even be declared (';' starts the rows):
   // the log is invalid and rejected, the database stays as it was.
   const std::string before = read_file( db );
   std::string drop = replace( two_planners(), "6 properties for each run\ngraph states INTEGER\n", "7 properties for each run\ntime REAL); DROP TABLE experiments; --\ngraph states INTEGER\n" );
   const process_result refused = merge_text( dir, "drop.log", replace( drop, "Experiment base", "Experiment drop" ), db );
   EXPECT_EQ( refused.status, 1 ) << refused.err;
   EXPECT_EQ( read_file( db ), before );
   // A later, ordinary log still merges (the reference's CHECK(0) column would refuse every row).
   const process_result again = merge( { "-d", db.string(), ( fixtures_dir() / "valid" / "ompl-2.0.log" ).string() } );
   ASSERT_EQ( again.status, 0 ) << again.err;
   EXPECT_EQ( database( db ).scalar( "SELECT count(*) FROM experiments" ), 2 );
   EXPECT_EQ( value_of( db, "SELECT \"a\"\"b\" FROM runs WHERE id = 1" ).r, 2.5 );
}

TEST( fixes, declared_types_come_from_the_whitelist )
{
   EXPECT_EQ( storage::safe_type( "REAL" ), "REAL" );
   EXPECT_EQ( storage::safe_type( "real" ), "real" );
   EXPECT_EQ( storage::safe_type( "VARCHAR(128)" ), "VARCHAR(128)" );
   EXPECT_EQ( storage::safe_type( "BIGINT" ), "BIGINT" );
   EXPECT_EQ( storage::safe_type( "FLOAT" ), "REAL" );
   EXPECT_EQ( storage::safe_type( "FLOATINGPOINT" ), "INTEGER" );   // SQLite's rule: "INT" wins, as for the reference
   EXPECT_EQ( storage::safe_type( "bool" ), "NUMERIC" );
   EXPECT_EQ( storage::safe_type( "CHECK(0)" ), "NUMERIC" );
   EXPECT_EQ( storage::safe_type( "VARCHAR(12);" ), "TEXT" );
   EXPECT_EQ( storage::safe_type( "" ), "" );
   EXPECT_EQ( storage::quote_identifier( "a\"b" ), "\"a\"\"b\"" );
}

TEST( fixes, values_are_always_bound )
{
   temp_dir dir;
   std::string log = read_file( fixtures_dir() / "valid" / "robowflex-rb.log" );
   const std::size_t at = log.find( "; host1; " );
   ASSERT_NE( at, std::string::npos );
   log.replace( at + 2, 5, "x');DROP TABLE runs;--" );
   const process_result r = merge_text( dir, "values.log", log, dir / "ours.db" );
   ASSERT_EQ( r.status, 0 ) << r.err;
   EXPECT_EQ( database( dir / "ours.db" ).scalar( "SELECT count(*) FROM runs WHERE machine_hostname = 'x'');DROP TABLE runs;--'" ), 1 );
}

TEST( fixes, double_quoted_strings_are_off )
{
   temp_dir dir;
   sqlite::connection c( ( dir / "dqs.db" ).string() );
   sqlite::create_schema( c.get() );
   EXPECT_THROW( c.execute( "SELECT \"no such column\" FROM experiments" ), sqlite::error );
   EXPECT_THROW( c.execute( "CREATE INDEX i ON experiments(\"nothing\")" ), sqlite::error );
}

}  // namespace

}  // namespace benchlog::test
