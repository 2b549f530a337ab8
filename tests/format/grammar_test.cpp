// The grammar of libformat/src/grammar.hpp rule by rule (spec/format.md, section 2):
// one test per rule, named after it, with inputs it accepts and rejects, plus
// PEGTL's grammar analysis and the error messages of the rules that must match.
// Long because it is one file on purpose: one test per rule, in the order of grammar.hpp,
// so that the grammar and its tests read side by side.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <string_view>

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze.hpp>

#include "benchlog/diagnostic.hpp"
#include "format_support.hpp"
#include "grammar.hpp"

namespace {

namespace pegtl = tao::pegtl;
namespace g = benchlog::grammar;

enum class result { accept, reject, raise };

std::ostream& operator<<( std::ostream& o, result r )
{
   return o << ( r == result::accept ? "accept" : ( r == result::reject ? "reject" : "raise" ) );
}

std::string shown( std::string_view text )
{
   std::string out = "\"";
   for( const char c : text ) {
      if( c == '\n' ) {
         out += "\\n";
      }
      else if( c == '\r' ) {
         out += "\\r";
      }
      else {
         out += c;
      }
   }
   return out + "\"";
}

// The whole text matches the rule: parse< seq< Rule, eof > >.
template< typename Rule >
result whole( std::string_view text )
{
   pegtl::memory_input<> in( text.data(), text.size(), "test" );
   try {
      return pegtl::parse< pegtl::seq< Rule, pegtl::eof > >( in ) ? result::accept : result::reject;
   }
   catch( const pegtl::parse_error& ) {
      return result::raise;
   }
}

// How many bytes the rule consumes from the start of the text (-1: no match, -2: raised).
template< typename Rule >
long consumed( std::string_view text )
{
   pegtl::memory_input<> in( text.data(), text.size(), "test" );
   try {
      if( !pegtl::parse< Rule >( in ) ) {
         return -1;
      }
      return long( in.current() - in.begin() );
   }
   catch( const pegtl::parse_error& ) {
      return -2;
   }
}

// The code of the error raised with the project's control (messages start with it).
template< typename Rule >
std::string raised_code( std::string_view text )
{
   pegtl::memory_input<> in( text.data(), text.size(), "test" );
   try {
      pegtl::parse< Rule, pegtl::nothing, g::control >( in );
   }
   catch( const pegtl::parse_error& e ) {
      const std::string m( e.message() );
      return m.substr( 0, m.find( ' ' ) );
   }
   return "";
}

#define ACCEPTS( R, text ) EXPECT_EQ( whole< g::R >( text ), result::accept ) << #R << " on " << shown( text )
#define REJECTS( R, text ) EXPECT_EQ( whole< g::R >( text ), result::reject ) << #R << " on " << shown( text )
#define RAISES( R, text ) EXPECT_EQ( whole< g::R >( text ), result::raise ) << #R << " on " << shown( text )
#define CONSUMES( R, text, n ) EXPECT_EQ( consumed< g::R >( text ), long( n ) ) << #R << " on " << shown( text )

// A small but complete OMPL log, and its parts.
const std::string preamble_text =
   "OMPL version 1.6.0\n"
   "Experiment wall2d\n"
   "1 experiment properties\n"
   "wall height REAL = 0.9\n"
   "Running on vm\n"
   "Starting at 2026-12-13 00:38:20\n"
   "<<<|\nsetup text\n|>>>\n"
   "<<<|\ncpu text\n|>>>\n"
   "11020494337265885 is the random seed\n"
   "0.1 seconds per run\n"
   "1000 MB per run\n"
   "1 runs per planner\n"
   "1.36984 seconds spent to collect the data\n"
   "1 enum type\n"
   "status|Unknown status|Timeout\n"
   "1 planners\n";
const std::string progress_text =
   "2 progress properties for each run\n"
   "best cost REAL\n"
   "time REAL\n"
   "1 runs\n"
   "1.9,0.05,;1.8,0.1,;\n";
const std::string planner_text =
   "geometric_RRTstar\n"
   "1 common properties\n"
   "range = 0.28\n"
   "2 properties for each run\n"
   "solved BOOLEAN\n"
   "time REAL\n"
   "1 runs\n"
   "1; 0.1; \n" +
   progress_text + ".\n";

// ---------------------------------------------------------------- hand-written rules

TEST( grammar_rule, line_text )
{
   ACCEPTS( line_text, "" );
   ACCEPTS( line_text, "a b; c" );
   ACCEPTS( line_text, "ends with CR\r" );   // a lone CR is text
   REJECTS( line_text, "abc\n" );            // stops before the LF
   REJECTS( line_text, "abc\r\n" );          // and before the CR of CRLF
   CONSUMES( line_text, "abc\r\nx", 3 );
   CONSUMES( line_text, "a\rb\n", 3 );
}

TEST( grammar_rule, full_line )
{
   ACCEPTS( full_line, "abc\n" );
   ACCEPTS( full_line, "abc" );   // the last line may lack its newline
   ACCEPTS( full_line, "\n" );
   ACCEPTS( full_line, "abc\r\n" );
   REJECTS( full_line, "" );      // consumes at least one byte, so it can repeat
   CONSUMES( full_line, "a\nb\n", 2 );
}

TEST( grammar_rule, block_text )
{
   CONSUMES( block_text, "text\n|>>>\n", 5 );
   CONSUMES( block_text, "|>>>\n", 0 );                 // an empty block (robowflex R-b)
   CONSUMES( block_text, "text|>>>\n", 4 );             // text without its final newline (W402)
   CONSUMES( block_text, "a|>>>b\n|>>>", 7 );           // "|>>>" ends the block only at a line end
   CONSUMES( block_text, "a\r\n|>>>\r\n", 3 );
   CONSUMES( block_text, "text\n", -1 );                // never closed
   CONSUMES( block_text, "text\n|>>> \n", -1 );
}

// ---------------------------------------------------------------- tokens and lines

TEST( grammar_rule, sp )
{
   ACCEPTS( sp, " " );
   REJECTS( sp, "" );
   REJECTS( sp, "  " );
   REJECTS( sp, "\t" );
}

TEST( grammar_rule, token )
{
   ACCEPTS( token, "23" );
   ACCEPTS( token, "-1" );
   ACCEPTS( token, "1.5e+308" );
   ACCEPTS( token, "abc;" );   // numbers are the validator's business
   REJECTS( token, "" );
   REJECTS( token, "1 2" );
   REJECTS( token, "1\t" );
   REJECTS( token, "1\n" );
}

TEST( grammar_rule, nonempty_text )
{
   ACCEPTS( nonempty_text, "a" );
   ACCEPTS( nonempty_text, "a b" );
   REJECTS( nonempty_text, "" );
   REJECTS( nonempty_text, "\n" );
   REJECTS( nonempty_text, "\r\n" );
}

TEST( grammar_rule, blank_line )
{
   ACCEPTS( blank_line, "\n" );
   ACCEPTS( blank_line, "\r\n" );
   REJECTS( blank_line, "" );
   REJECTS( blank_line, " \n" );
}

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

// ---------------------------------------------------------------- the grammar as a whole

// PEGTL's analysis finds rules that could loop without consuming input.
TEST( grammar, analysis_finds_no_problem )
{
   EXPECT_EQ( pegtl::analyze< g::logfile >( 1 ), 0u );
}

// Every rule of grammar.hpp has its test above (named after the rule).
TEST( grammar, every_rule_is_tested )
{
   const std::string header = benchlog::test::slurp( benchlog::test::source_dir() / "libformat" / "src" / "grammar.hpp" );
   std::set< std::string > rules;
   const std::regex rule_re( R"(^struct ([a-z_]+)( :|$))", std::regex::multiline );
   for( auto it = std::sregex_iterator( header.begin(), header.end(), rule_re ); it != std::sregex_iterator(); ++it ) {
      if( ( *it )[ 1 ] != "error" ) {
         rules.insert( ( *it )[ 1 ] );
      }
   }
   ASSERT_GT( rules.size(), 50u );
   std::set< std::string > tested;
   const auto* unit = ::testing::UnitTest::GetInstance();
   for( int s = 0; s < unit->total_test_suite_count(); ++s ) {
      const auto* suite = unit->GetTestSuite( s );
      if( std::string( suite->name() ) == "grammar_rule" ) {
         for( int t = 0; t < suite->total_test_count(); ++t ) {
            tested.insert( suite->GetTestInfo( t )->name() );
         }
      }
   }
   for( const auto& r : rules ) {
      EXPECT_TRUE( tested.count( r ) ) << "rule '" << r << "' of grammar.hpp has no TEST( grammar_rule, " << r << " )";
   }
   for( const auto& t : tested ) {
      EXPECT_TRUE( rules.count( t ) ) << "TEST( grammar_rule, " << t << " ) names no rule of grammar.hpp";
   }
}

// The rules that must match carry a message that starts with an error code of the catalogue.
template< typename Rule >
void expect_message_code( const char* rule )
{
   const char* message = g::error_message< Rule >;
   ASSERT_NE( message, nullptr ) << rule;
   const std::string m( message );
   const std::string code = m.substr( 0, m.find( ' ' ) );
   bool found = false;
   for( const auto& c : benchlog::catalogue() ) {
      if( code == c.text ) {
         found = true;
         EXPECT_EQ( c.level, benchlog::severity::error ) << rule;
      }
   }
   EXPECT_TRUE( found ) << rule << ": " << m;
}

TEST( grammar, messages_carry_catalogue_codes )
{
#define MESSAGE( R ) expect_message_code< g::R >( #R )
   MESSAGE( experiment );
   MESSAGE( hostname );
   MESSAGE( date );
   MESSAGE( block_body );
   MESSAGE( block_open_end );
   MESSAGE( time_limit );
   MESSAGE( total_time );
   MESSAGE( num_planners );
   MESSAGE( num_common_properties );
   MESSAGE( planner_property );
   MESSAGE( num_run_properties );
   MESSAGE( num_run_measurements );
   MESSAGE( planner_end );
   MESSAGE( num_progress_runs );
   MESSAGE( exp_property );
   MESSAGE( enum_ );
   MESSAGE( end_of_log );
#undef MESSAGE
   // Every rule used under must<> has a message: the grammar raises no PEGTL-internal text.
   const std::string header = benchlog::test::slurp( benchlog::test::source_dir() / "libformat" / "src" / "grammar.hpp" );
   const std::regex must_re( R"(must< ([a-z_]+) >)" );
   for( auto it = std::sregex_iterator( header.begin(), header.end(), must_re ); it != std::sregex_iterator(); ++it ) {
      const std::string rule = ( *it )[ 1 ];
      EXPECT_NE( header.find( "error_message< " + rule + " >" ), std::string::npos ) << "must< " << rule << " > has no error_message";
   }
}

}  // namespace
