// PEG-ified grammar of the OMPL benchmark log, spec/format.md section 2.
//
// Rule names follow the EBNF published with OMPL (doc/markdown/benchmark.md);
// where that EBNF is wrong or too narrow for real producers, the rule accepts
// what producers write and spec/format.md says so. The grammar is structural:
// sections end at the line that starts the next one, not after the declared
// number of lines. Counts, types and values are checked by the validator, which
// can then report every mismatch instead of stopping at the first.
#pragma once

#include <cstddef>
#include <cstring>
#include <string_view>

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

namespace benchlog::grammar {

namespace pegtl = tao::pegtl;

using pegtl::at;
using pegtl::eof;
using pegtl::eolf;
using pegtl::must;
using pegtl::not_at;
using pegtl::not_one;
using pegtl::one;
using pegtl::opt;
using pegtl::plus;
using pegtl::seq;
using pegtl::sor;
using pegtl::star;

// line_text ::= { any byte but LF, and but the CR of a CRLF }
// Hand-written (memchr) because run rows are most of a log's bytes.
struct line_text
{
   using rule_t = line_text;
   using subs_t = pegtl::empty_list;

   template< typename ParseInput >
   static bool match( ParseInput& in ) noexcept( noexcept( in.size( 1 ) ) )
   {
      const char* begin = in.current();
      const std::size_t available = in.size( 0 );
      const void* lf = std::memchr( begin, '\n', available );
      std::size_t n = ( lf == nullptr ) ? available : std::size_t( static_cast< const char* >( lf ) - begin );
      if( n > 0 && begin[ n - 1 ] == '\r' && lf != nullptr ) {
         --n;
      }
      in.bump_in_this_line( n );
      return true;
   }
};

// full_line ::= byte { byte } [EOL] | EOL
// A whole line with its line end; consumes at least one byte, so it can repeat.
struct full_line
{
   using rule_t = full_line;
   using subs_t = pegtl::empty_list;

   template< typename ParseInput >
   static bool match( ParseInput& in ) noexcept( noexcept( in.size( 1 ) ) )
   {
      const char* begin = in.current();
      const std::size_t available = in.size( 0 );
      // A page ahead, so that the next page's lines are on their way when the
      // rows get there: the hardware's prefetcher stops at page ends, and this
      // first touch was the validation's biggest stall (callgrind cannot see it;
      // perf: validation of the 20 MB log 28.1 -> 25.1 ms median under load).
      __builtin_prefetch( begin + 4096 );
      const void* lf = std::memchr( begin, '\n', available );
      if( lf == nullptr ) {
         in.bump_in_this_line( available );
         return available > 0;
      }
      in.bump_to_next_line( std::size_t( static_cast< const char* >( lf ) - begin ) + 1 );
      return true;
   }
};

// block_text ::= { byte } (up to the first "|>>>" that ends a line)
// Finds the terminator of a multi-line block. The reference reader only ends a
// block at a line that starts with "|>>>"; producers whose text lacks a final
// newline write "...text|>>>", which ends the block here too (warning W402).
struct block_text
{
   using rule_t = block_text;
   using subs_t = pegtl::empty_list;

   template< typename ParseInput >
   static bool match( ParseInput& in )
   {
      const std::string_view rest( in.current(), in.size( 0 ) );
      for( std::size_t at_pos = rest.find( "|>>>" ); at_pos != std::string_view::npos; at_pos = rest.find( "|>>>", at_pos + 1 ) ) {
         const std::size_t after = at_pos + 4;
         if( after == rest.size() || rest[ after ] == '\n' || ( rest[ after ] == '\r' && after + 1 < rest.size() && rest[ after + 1 ] == '\n' ) ) {
            in.bump( at_pos );
            return true;
         }
      }
      return false;
   }
};

// clang-format off
// sp ::= " "
struct sp : one< ' ' > {};
// token ::= non-blank { non-blank }   (a number, checked by the validator)
struct token : plus< not_one< ' ', '\t', '\r', '\n' > > {};
// nonempty_text ::= byte { byte }   (up to the end of the line)
struct nonempty_text : seq< at< not_one< '\r', '\n' > >, line_text > {};
// blank_line ::= EOL
struct blank_line : pegtl::eol {};

// version ::= library_name " version" [" " version_number] EOL
struct library_name : plus< not_one< ' ', '\r', '\n' > > {};
struct version : seq< library_name, TAO_PEGTL_STRING( " version" ), opt< sp, line_text >, eolf > {};
// metadata_line ::= ("Git " text | library_name " version" text) EOL   (moveit_benchmark_suite)
struct experiment_keyword : TAO_PEGTL_STRING( "Experiment" ) {};
struct metadata_line : seq< not_at< experiment_keyword >, sor< seq< TAO_PEGTL_STRING( "Git " ), line_text >, seq< library_name, TAO_PEGTL_STRING( " version" ), line_text > >, eolf > {};
// experiment ::= "Experiment" [" " experiment_name] EOL
struct experiment : seq< experiment_keyword, opt< sp, line_text >, eolf > {};
// exp_property_count ::= int " experiment properties" EOL
struct exp_property_count : seq< token, TAO_PEGTL_STRING( " experiment properties" ), eolf > {};
// exp_property ::= property_name [" " property_type] " = " property_value EOL
struct exp_property_key : plus< not_at< TAO_PEGTL_STRING( " = " ) >, not_one< '\r', '\n' > > {};
struct exp_property : seq< exp_property_key, TAO_PEGTL_STRING( " = " ), line_text, eolf > {};
// hostname ::= "Running on" [" " host] EOL
struct hostname_keyword : TAO_PEGTL_STRING( "Running on" ) {};
struct hostname : seq< hostname_keyword, opt< sp, line_text >, eolf > {};
// exp_properties ::= { exp_property }   (until "Running on")
struct exp_properties : star< not_at< hostname_keyword >, not_at< eof >, must< exp_property > > {};
// date ::= "Starting at" [" " date_string] EOL
struct date : seq< TAO_PEGTL_STRING( "Starting at" ), opt< sp, line_text >, eolf > {};
// goal_name ::= "Goal name" [" " goal] EOL   (MoveIt legacy)
struct goal_name : seq< TAO_PEGTL_STRING( "Goal name" ), opt< sp, line_text >, eolf > {};
// start_name ::= "Start name" [" " start] EOL   (benninge fork of MoveIt legacy)
struct start_name : seq< TAO_PEGTL_STRING( "Start name" ), opt< sp, line_text >, eolf > {};
// multi_line_string ::= "<<<|" EOL block_text "|>>>" EOL
struct block_open : TAO_PEGTL_STRING( "<<<|" ) {};
struct block_open_end : pegtl::eol {};
struct block_close : seq< TAO_PEGTL_STRING( "|>>>" ), eolf > {};
struct block_body : seq< block_text, block_close > {};
struct multi_line_string : seq< block_open, must< block_open_end >, must< block_body > > {};
// setup ::= multi_line_string
struct setup : multi_line_string {};
// cpuinfo ::= multi_line_string
struct cpuinfo : multi_line_string {};
// random_seed ::= int " is the random seed" EOL
struct random_seed : seq< token, TAO_PEGTL_STRING( " is the random seed" ), eolf > {};
// time_limit ::= float " seconds per run" EOL
struct time_limit : seq< token, TAO_PEGTL_STRING( " seconds per run" ), eolf > {};
// memory_limit ::= float " MB per run" EOL
struct memory_limit : seq< token, TAO_PEGTL_STRING( " MB per run" ), eolf > {};
// num_runs ::= int " runs per planner" EOL
struct num_runs : seq< token, TAO_PEGTL_STRING( " runs per planner" ), eolf > {};
// total_time ::= float " seconds spent to collect the data" EOL
struct total_time : seq< token, TAO_PEGTL_STRING( " seconds spent to collect the data" ), eolf > {};
// num_enums ::= int " enum " ("type" | "types") EOL
struct num_enums : seq< token, TAO_PEGTL_STRING( " enum " ), plus< not_one< ' ', '\r', '\n' > >, eolf > {};
// num_planners ::= int " planners" EOL
struct num_planners_line : seq< token, TAO_PEGTL_STRING( " planners" ), eolf > {};
struct num_planners : num_planners_line {};
// enum ::= enum_name "|" enum_values EOL
struct enum_name : plus< not_one< '|', '\r', '\n' > > {};
struct enum_ : seq< enum_name, one< '|' >, line_text, eolf > {};  // NOLINT
// enums ::= { enum }   (until "<n> planners")
struct enums : star< not_at< num_planners_line >, not_at< eof >, must< enum_ > > {};

// preamble ::= [version {metadata_line}] experiment [exp_property_count exp_properties]
//              hostname date [goal_name] [start_name] [setup [cpuinfo]] [random_seed]
//              time_limit [memory_limit] [num_runs] total_time [num_enums enums] num_planners
struct preamble : seq< opt< version, star< metadata_line > >,
                       must< experiment >,
                       opt< exp_property_count, exp_properties >,
                       must< hostname >,
                       must< date >,
                       opt< goal_name >,
                       opt< start_name >,
                       opt< setup, opt< cpuinfo > >,
                       opt< random_seed >,
                       must< time_limit >,
                       opt< memory_limit >,
                       opt< num_runs >,
                       must< total_time >,
                       opt< num_enums, enums >,
                       must< num_planners > > {};

// planner_name ::= text EOL
struct planner_name : seq< nonempty_text, eolf > {};
// num_common_properties ::= int " common properties" EOL
struct num_common_properties : seq< token, TAO_PEGTL_STRING( " common properties" ), eolf > {};
// num_run_properties ::= int " properties for each run" EOL
struct num_run_properties_line : seq< token, TAO_PEGTL_STRING( " properties for each run" ), eolf > {};
struct num_run_properties : num_run_properties_line {};
// planner_property ::= property_name " = " property_value EOL
struct planner_property : seq< exp_property_key, TAO_PEGTL_STRING( " = " ), line_text, eolf > {};
// planner_properties ::= { planner_property }   (until "<n> properties for each run")
struct planner_properties : star< not_at< num_run_properties_line >, not_at< eof >, must< planner_property > > {};
// property ::= property_name [" " property_type] EOL   (no ";" or ",": those start the rows)
struct property : seq< plus< not_one< ';', ',', '\r', '\n' > >, eolf > {};
// num_run_measurements ::= int " runs" EOL
struct count_runs_line : seq< token, TAO_PEGTL_STRING( " runs" ), eolf > {};
struct num_run_measurements : count_runs_line {};
// run_properties ::= { property }   (until "<n> runs")
struct run_properties : star< not_at< count_runs_line >, property > {};
// planner_end ::= "." EOL
struct planner_end_line : seq< one< '.' >, eolf > {};
struct planner_end : planner_end_line {};
// num_progress_properties ::= int " progress properties for each run" EOL
struct num_progress_properties : seq< token, TAO_PEGTL_STRING( " progress properties for each run" ), eolf > {};
// run_measurement ::= [data {"; " data}] ["; "] EOL
struct run_measurement : full_line {};
// run_measurements ::= { run_measurement }   (until "." or the progress header)
struct run_measurements : star< not_at< planner_end_line >, not_at< num_progress_properties >, not_at< eof >, run_measurement > {};
// progress_property ::= property
struct progress_property : property {};
// progress_properties ::= { progress_property }   (until "<n> runs")
struct progress_properties : star< not_at< count_runs_line >, progress_property > {};
// num_progress_runs ::= int " runs" EOL
struct num_progress_runs : count_runs_line {};
// progress_measurement ::= { prog_run_data ";" } EOL ; prog_run_data ::= { data "," }
struct progress_measurement : full_line {};
// progress_measurements ::= { progress_measurement }   (until ".")
struct progress_measurements : star< not_at< planner_end_line >, not_at< eof >, progress_measurement > {};
// progress ::= num_progress_properties progress_properties num_progress_runs progress_measurements
struct progress : seq< num_progress_properties, progress_properties, must< num_progress_runs >, progress_measurements > {};

// planner_data ::= planner_name num_common_properties planner_properties
//                  num_run_properties run_properties num_run_measurements run_measurements
//                  [progress] planner_end
struct planner_data : seq< planner_name,
                           must< num_common_properties >,
                           planner_properties,
                           must< num_run_properties >,
                           run_properties,
                           must< num_run_measurements >,
                           run_measurements,
                           opt< progress >,
                           must< planner_end > > {};
// end_of_log ::= { blank_line } EOF
struct end_of_log : seq< star< blank_line >, eof > {};
// planners_data ::= { planner_data }
struct planners_data : star< planner_data > {};

// logfile ::= preamble planners_data end_of_log
struct logfile : seq< preamble, planners_data, must< end_of_log > > {};
// clang-format on

// Error messages of the rules that must match, each starting with its code
// (spec/errors.md). Rules without a message fail locally and backtrack.
template< typename Rule >
inline constexpr const char* error_message = nullptr;

// clang-format off
template<> inline constexpr auto error_message< experiment > = "E101 expected 'Experiment <name>'";
template<> inline constexpr auto error_message< hostname > = "E102 expected 'Running on <host>'";
template<> inline constexpr auto error_message< date > = "E103 expected 'Starting at <date>'";
template<> inline constexpr auto error_message< block_body > = "E104 multi-line block is never closed by '|>>>'";
template<> inline constexpr auto error_message< block_open_end > = "E105 '<<<|' must end its line";
template<> inline constexpr auto error_message< time_limit > = "E106 expected '<seconds> seconds per run'";
template<> inline constexpr auto error_message< total_time > = "E107 expected '<seconds> seconds spent to collect the data'";
template<> inline constexpr auto error_message< num_planners > = "E108 expected '<n> planners'";
template<> inline constexpr auto error_message< num_common_properties > = "E109 expected '<n> common properties' after the planner name";
template<> inline constexpr auto error_message< planner_property > = "E110 expected a planner parameter '<name> = <value>' or '<n> properties for each run'";
template<> inline constexpr auto error_message< num_run_properties > = "E110 expected '<n> properties for each run'";
template<> inline constexpr auto error_message< num_run_measurements > = "E111 expected '<n> runs' after the run properties";
template<> inline constexpr auto error_message< planner_end > = "E112 expected '.' ending the planner block";
template<> inline constexpr auto error_message< num_progress_runs > = "E113 expected '<n> runs' after the progress properties";
template<> inline constexpr auto error_message< exp_property > = "E114 expected an experiment property '<name> <TYPE> = <value>' or 'Running on <host>'";
template<> inline constexpr auto error_message< enum_ > = "E115 expected an enum '<name>|<value>|...' or '<n> planners'";
template<> inline constexpr auto error_message< end_of_log > = "E116 unexpected content after the last planner";
// clang-format on

struct error
{
   template< typename Rule >
   static constexpr auto message = error_message< Rule >;
};

template< typename Rule >
using control = pegtl::must_if< error, pegtl::normal, false >::control< Rule >;

}  // namespace benchlog::grammar

// The hand-written rules for PEGTL's grammar analysis.
namespace tao::pegtl {
template< typename Name >
struct analyze_traits< Name, benchlog::grammar::line_text > : analyze_opt_traits<>
{};
template< typename Name >
struct analyze_traits< Name, benchlog::grammar::block_text > : analyze_opt_traits<>
{};
template< typename Name >
struct analyze_traits< Name, benchlog::grammar::full_line > : analyze_any_traits<>
{};
}  // namespace tao::pegtl
