// The preamble rules of libformat/src/grammar.hpp (spec/format.md, section 2): one
// test per rule, named after it, in the order of grammar.hpp.
#include <gtest/gtest.h>

#include "grammar_support.hpp"

namespace {

using namespace benchlog::test;

// ---------------------------------------------------------------- preamble lines

TEST( grammar_rule, library_name )
{
   ACCEPTS( library_name, "OMPL" );
   ACCEPTS( library_name, "MoveIt!" );
   REJECTS( library_name, "" );
   REJECTS( library_name, "Move It" );
}

TEST( grammar_rule, version )
{
   ACCEPTS( version, "OMPL version 1.6.0\n" );
   ACCEPTS( version, "OMPL version \n" );   // OMPL 1.5.0-1.5.2 release builds (E11)
   ACCEPTS( version, "OMPL version\n" );
   ACCEPTS( version, "MoveIt! version 0.9.8-Alpha\n" );
   ACCEPTS( version, "MoveIt version 2.5.5-Alpha\r\n" );
   ACCEPTS( version, "OMPL version 1.5.2" );
   REJECTS( version, "OMPL 1.6.0\n" );
   REJECTS( version, "OMPL versions 1\n" );
   REJECTS( version, "Experiment x\n" );
}

TEST( grammar_rule, experiment_keyword )
{
   ACCEPTS( experiment_keyword, "Experiment" );
   REJECTS( experiment_keyword, "experiment" );
}

TEST( grammar_rule, metadata_line )
{
   ACCEPTS( metadata_line, "Git branch master\n" );
   ACCEPTS( metadata_line, "Git commit hash 6f4e5ab\n" );
   ACCEPTS( metadata_line, "FCL version 0.6.1\n" );
   REJECTS( metadata_line, "Experiment bbt_box\n" );
   REJECTS( metadata_line, "Running on host\n" );
   REJECTS( metadata_line, "Gitbranch master\n" );
}

TEST( grammar_rule, experiment )
{
   ACCEPTS( experiment, "Experiment wall2d\n" );
   ACCEPTS( experiment, "Experiment my wall experiment\n" );   // spaces (E7; W405)
   ACCEPTS( experiment, "Experiment\n" );
   ACCEPTS( experiment, "Experiment \n" );
   REJECTS( experiment, "experiment x\n" );
   REJECTS( experiment, "Experimentx\n" );
   REJECTS( experiment, "Running on x\n" );
}

TEST( grammar_rule, exp_property_count )
{
   ACCEPTS( exp_property_count, "2 experiment properties\n" );
   ACCEPTS( exp_property_count, "0 experiment properties\n" );
   ACCEPTS( exp_property_count, "x experiment properties\n" );   // E201 is the validator's
   REJECTS( exp_property_count, "2 experiment property\n" );
   REJECTS( exp_property_count, "experiment properties\n" );
}

TEST( grammar_rule, exp_property_key )
{
   ACCEPTS( exp_property_key, "wall height REAL" );
   ACCEPTS( exp_property_key, "n - k INTEGER" );
   REJECTS( exp_property_key, "" );
   REJECTS( exp_property_key, "a = b" );   // stops before " = "
   CONSUMES( exp_property_key, "a b = c", 3 );
}

TEST( grammar_rule, exp_property )
{
   ACCEPTS( exp_property, "num_obstacles INTEGER = 1\n" );
   ACCEPTS( exp_property, "wall height REAL = 0.9\n" );   // spaces around "=", multi-word names (E5)
   ACCEPTS( exp_property, "robot TEXT = panda\n" );        // text values (E5)
   ACCEPTS( exp_property, "num_obstacles = 1\n" );         // untyped, 2015-10-15 (W403)
   ACCEPTS( exp_property, "robot TEXT = \n" );
   ACCEPTS( exp_property, "x TEXT = a = b\n" );            // the value is the rest of the line
   REJECTS( exp_property, "wall height REAL 0.9\n" );
   REJECTS( exp_property, "a=1\n" );
   REJECTS( exp_property, " = 1\n" );
}

TEST( grammar_rule, exp_properties )
{
   ACCEPTS( exp_properties, "" );
   ACCEPTS( exp_properties, "a INTEGER = 1\nb REAL = 2\n" );
   CONSUMES( exp_properties, "a INTEGER = 1\nRunning on vm\n", 14 );
   RAISES( exp_properties, "a INTEGER = 1\nStarting at x\n" );
   EXPECT_EQ( raised_code< g::exp_properties >( "not a property\n" ), "E114" );
}

TEST( grammar_rule, hostname_keyword )
{
   ACCEPTS( hostname_keyword, "Running on" );
   REJECTS( hostname_keyword, "Running" );
}

TEST( grammar_rule, hostname )
{
   ACCEPTS( hostname, "Running on vm\n" );
   ACCEPTS( hostname, "Running on my host\n" );
   ACCEPTS( hostname, "Running on\n" );
   REJECTS( hostname, "Running vm\n" );
}

TEST( grammar_rule, date )
{
   ACCEPTS( date, "Starting at 2026-12-13 00:38:20\n" );         // OMPL >= 1.2 (E7)
   ACCEPTS( date, "Starting at 2013-04-24T21:46:50.351156\n" );  // ISO-extended
   ACCEPTS( date, "Starting at 2021-Jul-14 10:11:12.123456\n" ); // boost ptime (robowflex)
   REJECTS( date, "Started at 2026-12-13\n" );
}

TEST( grammar_rule, goal_name )
{
   ACCEPTS( goal_name, "Goal name Motion Plan Request 2\n" );
   ACCEPTS( goal_name, "Goal name kitchen.cabinet1_1\n" );
   REJECTS( goal_name, "Goal kitchen\n" );
}

TEST( grammar_rule, start_name )
{
   ACCEPTS( start_name, "Start name pr2_shelf_24\n" );
   REJECTS( start_name, "Starting at 2013-04-24\n" );
}

TEST( grammar_rule, block_open )
{
   ACCEPTS( block_open, "<<<|" );
   REJECTS( block_open, "<<|" );
}

TEST( grammar_rule, block_open_end )
{
   ACCEPTS( block_open_end, "\n" );
   ACCEPTS( block_open_end, "\r\n" );
   REJECTS( block_open_end, " setup\n" );
}

TEST( grammar_rule, block_close )
{
   ACCEPTS( block_close, "|>>>\n" );
   ACCEPTS( block_close, "|>>>\r\n" );
   ACCEPTS( block_close, "|>>>" );
   REJECTS( block_close, "|>>> \n" );
   REJECTS( block_close, "|>>\n" );
}

TEST( grammar_rule, block_body )
{
   ACCEPTS( block_body, "text\n|>>>\n" );
   ACCEPTS( block_body, "|>>>\n" );
   ACCEPTS( block_body, "text|>>>\n" );
   ACCEPTS( block_body, "a|>>>b\n|>>>\n" );
   REJECTS( block_body, "text\n" );
}

TEST( grammar_rule, multi_line_string )
{
   ACCEPTS( multi_line_string, "<<<|\ntext\nmore\n|>>>\n" );
   ACCEPTS( multi_line_string, "<<<|\n|>>>\n" );   // empty (E8)
   ACCEPTS( multi_line_string, "<<<|\r\ntext\r\n|>>>\r\n" );
   REJECTS( multi_line_string, "text\n" );
   RAISES( multi_line_string, "<<<|\ntext\n" );    // never closed: an error, never a hang
   RAISES( multi_line_string, "<<<| x\n|>>>\n" );
   EXPECT_EQ( raised_code< g::multi_line_string >( "<<<|\ntext\n" ), "E104" );
   EXPECT_EQ( raised_code< g::multi_line_string >( "<<<| x\n|>>>\n" ), "E105" );
}

TEST( grammar_rule, setup )
{
   ACCEPTS( setup, "<<<|\nProperties of the state space\n|>>>\n" );
   RAISES( setup, "<<<|\n" );
}

TEST( grammar_rule, cpuinfo )
{
   ACCEPTS( cpuinfo, "<<<|\nArchitecture: x86_64\n|>>>\n" );
   ACCEPTS( cpuinfo, "<<<|\n|>>>\n" );
}

TEST( grammar_rule, random_seed )
{
   ACCEPTS( random_seed, "11020494337265885 is the random seed\n" );
   ACCEPTS( random_seed, "18439175917001470142 is the random seed\n" );   // 64-bit
   ACCEPTS( random_seed, "0 is the random seed\n" );
   REJECTS( random_seed, "is the random seed\n" );
   REJECTS( random_seed, "0 is a random seed\n" );
}

TEST( grammar_rule, time_limit )
{
   ACCEPTS( time_limit, "0.1 seconds per run\n" );
   ACCEPTS( time_limit, "5 seconds per run\r\n" );
   REJECTS( time_limit, "0.1 second per run\n" );
}

TEST( grammar_rule, memory_limit )
{
   ACCEPTS( memory_limit, "1000 MB per run\n" );
   ACCEPTS( memory_limit, "-1 MB per run\n" );   // MoveIt, robowflex
   REJECTS( memory_limit, "1000 MiB per run\n" );
}

TEST( grammar_rule, num_runs )
{
   ACCEPTS( num_runs, "3 runs per planner\n" );
   ACCEPTS( num_runs, "0 runs per planner\n" );   // OMPL >= 1.5 runCount = 0 (E10)
   REJECTS( num_runs, "3 runs\n" );
}

TEST( grammar_rule, total_time )
{
   ACCEPTS( total_time, "1.36984 seconds spent to collect the data\n" );
   REJECTS( total_time, "1.36984 seconds spent\n" );
}

TEST( grammar_rule, num_enums )
{
   ACCEPTS( num_enums, "1 enum type\n" );
   ACCEPTS( num_enums, "0 enum types\n" );   // MoveIt, robowflex (E6)
   ACCEPTS( num_enums, "2 enum whatever\n" );
   REJECTS( num_enums, "1 enum\n" );
   REJECTS( num_enums, "1 enum type x\n" );
}

TEST( grammar_rule, num_planners_line )
{
   ACCEPTS( num_planners_line, "5 planners\n" );
   ACCEPTS( num_planners_line, "1 planners\n" );
   REJECTS( num_planners_line, "5 planner\n" );
   REJECTS( num_planners_line, "planners\n" );
}

TEST( grammar_rule, num_planners )
{
   ACCEPTS( num_planners, "0 planners\n" );
   REJECTS( num_planners, "geometric_RRT\n" );
}

TEST( grammar_rule, enum_name )
{
   ACCEPTS( enum_name, "status" );
   ACCEPTS( enum_name, "my status" );
   REJECTS( enum_name, "" );
   REJECTS( enum_name, "a|b" );
}

TEST( grammar_rule, enum_ )
{
   ACCEPTS( enum_, "status|Unknown status|Invalid start|Timeout\n" );
   ACCEPTS( enum_, "status|\n" );
   REJECTS( enum_, "status Unknown\n" );
   REJECTS( enum_, "|a|b\n" );
}

TEST( grammar_rule, enums )
{
   ACCEPTS( enums, "" );
   ACCEPTS( enums, "status|a|b\nother|c\n" );
   CONSUMES( enums, "status|a\n5 planners\n", 9 );
   RAISES( enums, "not an enum\n" );
   EXPECT_EQ( raised_code< g::enums >( "not an enum\n" ), "E115" );
}

TEST( grammar_rule, preamble )
{
   ACCEPTS( preamble, preamble_text );
   // OMPL 0.9.3-0.10: no version, properties, cpuinfo, enums.
   ACCEPTS( preamble, "Experiment x\nRunning on h\nStarting at 2011-01-01T00:00:00\n<<<|\ns\n|>>>\n1 is the random seed\n1 seconds per run\n1000 MB per run\n0.5 seconds spent to collect the data\n1 planners\n" );
   // MoveIt legacy L1 and the benninge fork.
   ACCEPTS( preamble, "Experiment k\nRunning on h\nStarting at 2014-01-01T10:11:12.123456\nGoal name Motion Plan Request 2\nStart name pr2_shelf_24\n10 seconds per run\n42.0181 seconds spent to collect the data\n1 planners\n" );
   // MoveIt legacy L0: setup block, no seed, no memory limit.
   ACCEPTS( preamble, "Experiment k\nRunning on h\nStarting at 2013-04-24T21:46:50\n<<<|\nROS\n|>>>\n5 seconds per run\n8.05 seconds spent to collect the data\n2 planners\n" );
   // moveit_benchmark_suite 2021: metadata lines before "Experiment".
   ACCEPTS( preamble, "MoveIt! version 1.1.5\nGit branch master\nGit commit hash 6f4e\nFCL version 0.6.1\nGit commit hash 6f4e\nExperiment b\nRunning on h\nStarting at 2021-Aug-02 21:38:07.123456\n<<<|\n|>>>\n0 is the random seed\n1 seconds per run\n-1 MB per run\n0.5 seconds spent to collect the data\n0 enum types\n1 planners\n" );
   EXPECT_EQ( raised_code< g::preamble >( "Running on h\n" ), "E101" );
   EXPECT_EQ( raised_code< g::preamble >( "Experiment x\nStarting at d\n" ), "E102" );
   EXPECT_EQ( raised_code< g::preamble >( "Experiment x\nRunning on h\n<<<|\n" ), "E103" );
   EXPECT_EQ( raised_code< g::preamble >( "Experiment x\nRunning on h\nStarting at d\n1000 MB per run\n" ), "E106" );
   EXPECT_EQ( raised_code< g::preamble >( "Experiment x\nRunning on h\nStarting at d\n1 seconds per run\n1 planners\n" ), "E107" );
   EXPECT_EQ( raised_code< g::preamble >( "Experiment x\nRunning on h\nStarting at d\n1 seconds per run\n1 seconds spent to collect the data\ngeometric_RRT\n" ), "E108" );
}

}  // namespace
