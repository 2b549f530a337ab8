// The planner rules of libformat/src/grammar.hpp (spec/format.md, section 2), up to
// the whole log: one test per rule, named after it, in the order of grammar.hpp.
#include <gtest/gtest.h>

#include "grammar_support.hpp"

namespace {

using namespace benchlog::test;

// ---------------------------------------------------------------- planner blocks

TEST( grammar_rule, planner_name )
{
   ACCEPTS( planner_name, "geometric_RRTConnect\n" );
   ACCEPTS( planner_name, "RRTConnectkConfigDefault (ompl)\n" );   // MoveIt >= 1.1 (E7)
   ACCEPTS( planner_name, "OMPL_whole_body[TRRTkConfigDefault]\n" );
   REJECTS( planner_name, "\n" );
   REJECTS( planner_name, "" );
}

TEST( grammar_rule, num_common_properties )
{
   ACCEPTS( num_common_properties, "7 common properties\n" );
   ACCEPTS( num_common_properties, "0 common properties\n" );
   REJECTS( num_common_properties, "7 common property\n" );
}

TEST( grammar_rule, num_run_properties_line )
{
   ACCEPTS( num_run_properties_line, "23 properties for each run\n" );
   REJECTS( num_run_properties_line, "23 properties per run\n" );
   REJECTS( num_run_properties_line, "3 progress properties for each run\n" );
}

TEST( grammar_rule, num_run_properties )
{
   ACCEPTS( num_run_properties, "0 properties for each run\n" );
   REJECTS( num_run_properties, "range = 0\n" );
}

TEST( grammar_rule, planner_property )
{
   ACCEPTS( planner_property, "range = 0.282843\n" );
   ACCEPTS( planner_property, "projection.cellsize.0 = 0.05\n" );
   ACCEPTS( planner_property, "range = \n" );
   REJECTS( planner_property, "range 0.28\n" );
}

TEST( grammar_rule, planner_properties )
{
   ACCEPTS( planner_properties, "" );
   ACCEPTS( planner_properties, "a = 1\nb = 2\n" );
   CONSUMES( planner_properties, "a = 1\n3 properties for each run\n", 6 );
   RAISES( planner_properties, "time REAL\n" );
   EXPECT_EQ( raised_code< g::planner_properties >( "time REAL\n" ), "E110" );
}

TEST( grammar_rule, property )
{
   ACCEPTS( property, "time REAL\n" );
   ACCEPTS( property, "best cost DOUBLE\n" );
   ACCEPTS( property, "status ENUM\n" );
   ACCEPTS( property, "machine_hostname VARCHAR(128)\n" );   // robowflex R-b
   ACCEPTS( property, "collisions\n" );                      // untyped (W422)
   ACCEPTS( property, "graph.motions INTEGER\n" );           // W404, still a property
   REJECTS( property, "1; 2; \n" );                          // ";" starts a row
   REJECTS( property, "1,2,;\n" );                           // "," starts a progress row
   REJECTS( property, "\n" );
}

TEST( grammar_rule, count_runs_line )
{
   ACCEPTS( count_runs_line, "3 runs\n" );
   ACCEPTS( count_runs_line, "0 runs\n" );
   REJECTS( count_runs_line, "3 runs per planner\n" );
   REJECTS( count_runs_line, "3 run\n" );
}

TEST( grammar_rule, num_run_measurements )
{
   ACCEPTS( num_run_measurements, "150 runs\n" );
   REJECTS( num_run_measurements, "time REAL\n" );
}

TEST( grammar_rule, run_properties )
{
   ACCEPTS( run_properties, "" );
   ACCEPTS( run_properties, "time REAL\nsolved BOOLEAN\n" );
   CONSUMES( run_properties, "time REAL\n2 runs\n", 10 );
   CONSUMES( run_properties, "1; 2; \n", 0 );
}

TEST( grammar_rule, planner_end_line )
{
   ACCEPTS( planner_end_line, ".\n" );
   ACCEPTS( planner_end_line, "." );
   ACCEPTS( planner_end_line, ".\r\n" );
   REJECTS( planner_end_line, ". \n" );
   REJECTS( planner_end_line, "..\n" );
}

TEST( grammar_rule, planner_end )
{
   ACCEPTS( planner_end, ".\n" );
   REJECTS( planner_end, "geometric_RRT\n" );
}

TEST( grammar_rule, num_progress_properties )
{
   ACCEPTS( num_progress_properties, "3 progress properties for each run\n" );   // leading space (E2)
   REJECTS( num_progress_properties, "3progress properties for each run\n" );
   REJECTS( num_progress_properties, "3 properties for each run\n" );
}

TEST( grammar_rule, run_measurement )
{
   ACCEPTS( run_measurement, "0; 1; 2.5; \n" );
   ACCEPTS( run_measurement, "0; 1; 2.5\n" );   // no trailing "; " (W401)
   ACCEPTS( run_measurement, "; ; ; \n" );      // missing values
   ACCEPTS( run_measurement, "\n" );            // a run of zero properties
   ACCEPTS( run_measurement, "0; 1" );
   REJECTS( run_measurement, "" );
}

TEST( grammar_rule, run_measurements )
{
   ACCEPTS( run_measurements, "" );   // "0 runs" (E10)
   CONSUMES( run_measurements, "1; 2; \n3; 4; \n.\n", 14 );
   CONSUMES( run_measurements, "1; 2; \n1 progress properties for each run\n", 7 );
   CONSUMES( run_measurements, "1; 2; \n", 7 );
}

TEST( grammar_rule, progress_property )
{
   ACCEPTS( progress_property, "best cost REAL\n" );
   ACCEPTS( progress_property, "iterations INTEGER\n" );
   REJECTS( progress_property, "1.9,1698,0.05,;\n" );
}

TEST( grammar_rule, progress_properties )
{
   ACCEPTS( progress_properties, "best cost REAL\ntime REAL\n" );
   CONSUMES( progress_properties, "time REAL\n3 runs\n", 10 );
}

TEST( grammar_rule, num_progress_runs )
{
   ACCEPTS( num_progress_runs, "3 runs\n" );
   REJECTS( num_progress_runs, "1.9,0.05,;\n" );
}

TEST( grammar_rule, progress_measurement )
{
   ACCEPTS( progress_measurement, "1.924893,1698,0.0500833,;1.916447,3027,0.100298,;\n" );   // trailing ";" (E3)
   ACCEPTS( progress_measurement, "\n" );   // a run without samples (E3)
   REJECTS( progress_measurement, "" );
}

TEST( grammar_rule, progress_measurements )
{
   ACCEPTS( progress_measurements, "" );
   CONSUMES( progress_measurements, "1,2,;\n\n3,4,;\n.\n", 13 );
}

TEST( grammar_rule, progress )
{
   ACCEPTS( progress, progress_text );
   ACCEPTS( progress, "1 progress properties for each run\ntime REAL\n0 runs\n" );
   RAISES( progress, "1 progress properties for each run\ntime REAL\n0.1,;\n" );
   EXPECT_EQ( raised_code< g::progress >( "1 progress properties for each run\ntime REAL\n0.1,;\n" ), "E113" );
}

TEST( grammar_rule, planner_data )
{
   ACCEPTS( planner_data, planner_text );
   ACCEPTS( planner_data, "OMPL_RRTConnect\n0 common properties\n1 properties for each run\nsolved BOOLEAN\n0 runs\n.\n" );
   EXPECT_EQ( raised_code< g::planner_data >( "geometric_RRT\nrange = 0\n" ), "E109" );
   EXPECT_EQ( raised_code< g::planner_data >( "geometric_RRT\n0 common properties\ntime REAL\n" ), "E110" );
   EXPECT_EQ( raised_code< g::planner_data >( "geometric_RRT\n0 common properties\n1 properties for each run\ntime REAL\n1; \n" ), "E111" );
   EXPECT_EQ( raised_code< g::planner_data >( "geometric_RRT\n0 common properties\n1 properties for each run\ntime REAL\n1 runs\n1; \n" ), "E112" );
}

TEST( grammar_rule, end_of_log )
{
   ACCEPTS( end_of_log, "" );
   ACCEPTS( end_of_log, "\n\n" );
   ACCEPTS( end_of_log, "\r\n" );
   REJECTS( end_of_log, "\nx\n" );
}

TEST( grammar_rule, planners_data )
{
   ACCEPTS( planners_data, "" );
   ACCEPTS( planners_data, planner_text + planner_text );
}

TEST( grammar_rule, logfile )
{
   ACCEPTS( logfile, preamble_text + planner_text );
   ACCEPTS( logfile, preamble_text + planner_text + "\n" );
   RAISES( logfile, "" );
   ACCEPTS( logfile, preamble_text );   // "1 planners" and none: the validator counts (E203), the grammar does not
   EXPECT_EQ( raised_code< g::logfile >( preamble_text + planner_text + "\nextra\n" ), "E116" );
   EXPECT_EQ( raised_code< g::logfile >( preamble_text + "geometric_RRT\n" ), "E109" );
}

}  // namespace
