// The data model of an OMPL benchmark log (spec/format.md).
//
// Every value keeps its original text: the model is lossless for everything the
// writer needs to reproduce a log in OMPL's layout byte for byte. Typed views of
// the text live in value.hpp.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace benchlog {

// 1-based line and column (in bytes), 0-based byte offset.
struct position {
   std::size_t line = 0;
   std::size_t column = 0;
   std::size_t byte = 0;
};

// The producers of the format (spec/format.md, "Dialects").
enum class dialect {
   unknown,
   ompl,                     // ompl::tools::Benchmark, any version (pre-1.0 logs have no version line)
   moveit_legacy_setup,      // MoveIt legacy L0 (2013): setup block, no seed, no memory limit
   moveit_legacy,            // MoveIt legacy L1 (2013-2015): "Goal name" instead of the setup block
   moveit_legacy_start,      // benninge fork of L1: "Goal name" and "Start name"
   moveit,                   // MoveIt 1 BenchmarkExecutor
   moveit2,                  // MoveIt 2 BenchmarkExecutor (booleans written true/false)
   robowflex,                // robowflex OMPLBenchmarkOutputter / OMPLPlanDataSetOutputter
   moveit_benchmark_suite,   // moveit_benchmark_suite 2021 (Git/FCL lines before "Experiment")
};

const char* to_string( dialect d ) noexcept;
// Accepts the names printed by to_string(); returns std::nullopt otherwise.
std::optional< dialect > dialect_from_string( const std::string& name );

// A line of the form "<count> <words>" such as "23 properties for each run".
// The count is kept as text: the validator decides whether it is a number.
struct count_line {
   std::string count;
   std::string words;   // the literal words after the count, e.g. "enum type" or "enum types"
   position pos;
};

// "<name> <TYPE>" of a run or progress property; type is empty for an untyped name.
struct property_decl {
   std::string name;
   std::string type;
   position pos;
};

// "<name> <TYPE> = <value>" (or the untyped "<name> = <value>" of October 2015).
struct experiment_property {
   std::string name;
   std::string type;
   std::string value;
   position pos;
};

// "<name> = <value>": a planner parameter.
struct common_property {
   std::string name;
   std::string value;
   position pos;
};

// "name|value0|value1|...": the descriptions of an enum, value i has description i.
struct enum_decl {
   std::string name;
   std::vector< std::string > values;
   position pos;
};

// A text between "<<<|" and "|>>>". The text is everything between the end of the
// opening line and the terminator, so it normally ends with a newline.
struct multi_line_block {
   std::string text;
   position pos;   // of the opening "<<<|"
};

// A header line that is neither standard nor known (moveit_benchmark_suite's
// "Git branch main", "FCL version 0.6"): kept verbatim.
struct metadata_line {
   std::string text;
   position pos;
};

struct text_line {
   std::string value;
   position pos;
};

struct preamble {
   // "<library> version <number>"; number may be empty (OMPL 1.5.0-1.5.2).
   std::optional< text_line > library;
   std::optional< text_line > version;
   std::vector< metadata_line > metadata;
   text_line experiment;
   std::optional< count_line > experiment_property_count;
   std::vector< experiment_property > experiment_properties;
   text_line hostname;
   text_line date;
   std::optional< text_line > goal_name;    // MoveIt legacy
   std::optional< text_line > start_name;   // benninge fork
   std::optional< multi_line_block > setup;
   std::optional< multi_line_block > cpuinfo;
   std::optional< text_line > seed;           // "<seed> is the random seed"
   text_line time_limit;                      // "<t> seconds per run"
   std::optional< text_line > memory_limit;   // "<m> MB per run"
   std::optional< text_line > run_count;      // "<n> runs per planner"
   text_line total_time;                      // "<t> seconds spent to collect the data"
   std::optional< count_line > enum_count;
   std::vector< enum_decl > enums;
   count_line planner_count;
};

// Everything of a planner block before its run rows.
struct planner_header {
   text_line name;
   count_line common_count;
   std::vector< common_property > common;
   count_line property_count;
   std::vector< property_decl > properties;
   count_line run_count;
};

struct run {
   std::vector< std::string > values;   // one cell per declared property, "" when missing
   bool trailing_separator = true;      // the row ended with "; " as OMPL writes it
   position pos;
};

// One progress sample: the values of the progress properties at one instant.
using progress_sample = std::vector< std::string >;

struct progress_run {
   std::vector< progress_sample > samples;
   position pos;
};

struct progress_header {
   count_line property_count;
   std::vector< property_decl > properties;
   count_line run_count;
};

struct progress_block {
   progress_header header;
   std::vector< progress_run > runs;
};

struct planner {
   planner_header header;
   std::vector< run > runs;
   std::optional< progress_block > progress;
   position end_pos;   // of the "." line
};

// How the bytes were laid out, so that the writer can reproduce them.
struct layout {
   bool crlf = false;             // lines end with "\r\n"
   bool cr = false;               // lines end with a lone "\r" (read as "\n"; W425)
   bool final_newline = true;     // the last line ends with a newline
};

struct document {
   preamble pre;
   std::vector< planner > planners;
   dialect detected = dialect::unknown;
   layout lines;
};

}  // namespace benchlog
