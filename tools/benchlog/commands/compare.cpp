// benchlog compare BASELINE CANDIDATE: is the candidate better or worse? Each side a
// log, several logs (BASE.log... vs CAND.log...), an SQLite database or a PostgreSQL
// URI; or one database with --baseline/--candidate selections or --planners A,B.
// Statistics and outputs: benchlog::compare (spec/compare.md).
#include <CLI/CLI.hpp>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>

#include "benchlog/backends.hpp"
#include "benchlog/compare.hpp"
#include "benchlog/storage.hpp"
#include "command.hpp"
#include "output.hpp"
#include "scratch.hpp"

namespace benchlog::cli {

namespace {

namespace fs = std::filesystem;

// The SQLite database that holds one side's runs (compare::load_side).
std::string side_database( const std::vector< std::string >& items, const std::string& side, scratch& temp, std::ostream& err )
{
   // command.hpp's rule: missing, unreadable or a directory 3; not a benchmark database 1.
   for( const auto& item : items ) {
      if( const int status = check_input( item, input_kind::log_or_database, "benchlog compare", err ); status >= 0 ) {
         throw input_failure{ status, "" };
      }
   }
   try {
      return compare::load_side( items, compare::is_database( items.front() ) && items.size() == 1 ? std::string() : temp.file( side + ".db" ) );
   }
   catch( const compare::compare_error& e ) {
      throw input_failure{ e.error_kind() == compare::compare_error::kind::usage ? exit_usage : e.error_kind() == compare::compare_error::kind::invalid ? int( exit_invalid ) : int( exit_io ), e.what() };
   }
}

// "benchlog compare: error: MESSAGE"; a diagnostic before the message's last line
// (a log that fails validation) is printed as it is.
void print_error( const std::string& message, std::ostream& err )
{
   if( message.empty() ) {
      return;
   }
   const auto cut = message.rfind( '\n' );
   err << ( cut == std::string::npos ? std::string() : message.substr( 0, cut + 1 ) ) << "benchlog compare: error: " << ( cut == std::string::npos ? message : message.substr( cut + 1 ) ) << '\n';
}

std::string side_label( const std::vector< std::string >& items, const compare::selection& s )
{
   std::string label;
   for( const auto& [ column, value ] : s.where ) {
      label += ( label.empty() ? "" : ", " ) + column + "=" + value;
   }
   if( !label.empty() ) {
      return label;
   }
   for( const auto& i : items ) {
      label += ( label.empty() ? "" : " + " ) + ( storage::is_postgres_target( i ) ? storage::shown_target( i ) : fs::path( i ).filename().string() );
   }
   return label;
}

int run_compare( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Is the candidate better or worse than the baseline? Success rates, censored time to solve and every other run attribute, tested, corrected for many tests, and judged against practical thresholds.",
                 "benchlog compare" );
   std::vector< std::string > inputs;
   std::vector< std::string > baseline_where;
   std::vector< std::string > candidate_where;
   std::string planners;
   std::string format = "text";
   std::string thresholds;
   std::string directions;
   std::string correction = "holm";
   bool runs_needed = false;
   bool wide = false;
   compare::options options;
   app.add_option( "INPUT", inputs, "BASELINE CANDIDATE (each a log, an SQLite database or a PostgreSQL URI), BASE.log... vs CAND.log..., or one database with --baseline/--candidate or --planners" )
      ->required();
   app.add_option( "--baseline", baseline_where, "the baseline's experiments: COLUMN=VALUE of the experiments table (repeatable, all must hold), e.g. 'version=OMPL 1.5.2'" )
      ->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--candidate", candidate_where, "the candidate's experiments, as --baseline" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--planners", planners, "A,B: compare planner A (baseline) with planner B (candidate) on the same experiments" );
   app.add_option( "--experiment", options.experiments, "only this experiment (repeatable)" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--attribute", options.attributes, "compare this run attribute (repeatable); 'all' for every one (default: solved, time and the solution length/cost attributes)" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--alpha", options.alpha, "significance level after correction" )->capture_default_str();
   app.add_option( "--correction", correction, "over all the tests of this call: holm (family-wise), bh (false discovery rate) or none" )->check( CLI::IsMember( { "holm", "bh", "none" } ) )->capture_default_str();
   app.add_option( "--threshold", thresholds, "practical thresholds NAME=VALUE[,...]: % = relative change, pt = points of a rate; names are attributes, 'rates' or 'default' (defaults: time=10%,rates=5pt,default=10%)" );
   app.add_option( "--direction", directions, "NAME=lower|higher|none[,...]: which way is better, for attributes the built-in table does not know (or to override it)" );
   app.add_option( "--min-runs", options.min_runs, "runs a side below which the verdict is 'not enough runs'" )->capture_default_str();
   app.add_flag( "--pool", options.pool, "pool experiments that share a name but differ in time limit, memory limit, version, host or parameters (kept apart by default)" );
   app.add_flag( "--wide", wide, "the full text table (n, intervals, p-values, detectable change) instead of the compact one within 100 columns" );
   app.add_flag( "--runs-needed", runs_needed, "print, for each attribute, the runs a side that would show a 10, 25 and 50% change with 80% power" );
   app.add_option( "--format", format, "text (an aligned table, coloured on a terminal unless NO_COLOR is set), markdown (for a pull-request comment) or json (spec/compare.schema.json)" )
      ->check( CLI::IsMember( { "text", "markdown", "json" } ) )->capture_default_str();
   app.footer( "Exit codes: 0 no regression, 1 a regression or nothing tested (no planner in common, ...), 2 usage (also an unknown attribute, planner or selection value), 3 an input cannot be read (missing, invalid log, database error).\n"
               "Examples: benchlog compare main.db pr.db\n"
               "          benchlog compare results.db --baseline 'version=OMPL 1.5.2' --candidate 'version=OMPL 1.6.0'\n"
               "          benchlog compare maze.db --planners RRT,RRTConnect --format markdown" );
   if( const int rc = parse_arguments( app, args, out, err ); rc >= 0 ) {
      return rc;
   }
   const auto usage = [ & ]( const std::string& message ) {
      err << "benchlog compare: error: " << message << "\nRun with --help for more information.\n";
      return exit_usage;
   };
   compare::input baseline;
   compare::input candidate;
   std::vector< std::string > base_items;
   std::vector< std::string > cand_items;
   try {
      for( const auto& w : baseline_where ) {
         baseline.select.where.push_back( compare::parse_condition( w ) );
      }
      for( const auto& w : candidate_where ) {
         candidate.select.where.push_back( compare::parse_condition( w ) );
      }
      compare::parse_thresholds( thresholds, options );
      compare::parse_directions( directions, options );
   }
   catch( const compare::compare_error& e ) {
      return usage( e.what() );
   }
   options.adjust = correction == "bh" ? compare::correction::bh : correction == "none" ? compare::correction::none : compare::correction::holm;
   if( !planners.empty() ) {
      const auto comma = planners.find( ',' );
      if( comma == std::string::npos || comma == 0 || comma + 1 == planners.size() || planners.find( ',', comma + 1 ) != std::string::npos ) {
         return usage( "--planners takes two planner names: A,B" );
      }
      options.planner_pair = { planners.substr( 0, comma ), planners.substr( comma + 1 ) };
   }
   const bool selections = !baseline_where.empty() || !candidate_where.empty() || !planners.empty();
   const auto vs = std::find( inputs.begin(), inputs.end(), "vs" );
   if( vs != inputs.end() ) {
      base_items.assign( inputs.begin(), vs );
      cand_items.assign( vs + 1, inputs.end() );
      if( base_items.empty() || cand_items.empty() ) {
         return usage( "give inputs on both sides of 'vs'" );
      }
   }
   else if( inputs.size() == 2 ) {
      base_items = { inputs[ 0 ] };
      cand_items = { inputs[ 1 ] };
   }
   else if( inputs.size() == 1 && selections ) {
      base_items = cand_items = inputs;
   }
   else if( inputs.size() == 1 ) {
      return usage( "one input compares nothing: give BASELINE CANDIDATE, or select the two sides with --baseline/--candidate or --planners" );
   }
   else {
      return usage( "several inputs: separate the baseline's from the candidate's with 'vs' (a.log b.log vs c.log d.log)" );
   }
   baseline.label = side_label( base_items, baseline.select );
   candidate.label = side_label( cand_items, candidate.select );
   if( !options.planner_pair.first.empty() ) {
      baseline.label += ( baseline.label.empty() ? "" : ": " ) + options.planner_pair.first;
      candidate.label += ( candidate.label.empty() ? "" : ": " ) + options.planner_pair.second;
   }
   try {
      scratch temp;
      baseline.database = side_database( base_items, "baseline", temp, err );
      candidate.database = base_items == cand_items ? baseline.database : side_database( cand_items, "candidate", temp, err );
      const compare::result r = compare::compare( baseline, candidate, options );
      if( format == "json" ) {
         compare::write_json( r, out );
      }
      else if( format == "markdown" ) {
         compare::write_markdown( r, out, runs_needed );
      }
      else {
         const char* no_colour = std::getenv( "NO_COLOR" );
         compare::write_text( r, out, is_terminal( out ) && ( no_colour == nullptr || *no_colour == '\0' ), runs_needed, wide );
      }
      out.flush();
      if( !out ) {
         return exit_io;
      }
      if( !r.nothing_compared.empty() ) {
         err << "benchlog compare: error: nothing tested: " << r.nothing_compared << '\n';
         return exit_invalid;
      }
      return r.regression() ? exit_invalid : exit_ok;
   }
   catch( const input_failure& f ) {
      print_error( f.message, err );
      return f.code;
   }
   catch( const compare::compare_error& e ) {
      print_error( e.what(), err );
      // command.hpp's rule: a log or database that is not what compare reads is invalid input (1).
      return e.error_kind() == compare::compare_error::kind::usage ? exit_usage : e.error_kind() == compare::compare_error::kind::invalid ? exit_invalid : exit_io;
   }
   catch( const std::bad_alloc& ) {
      err << "benchlog compare: error: out of memory\n";
      return exit_io;
   }
}

}  // namespace

BENCHLOG_COMMAND( "compare", "is the candidate better or worse than the baseline? (statistical tests, a verdict for CI)", run_compare );

}  // namespace benchlog::cli
