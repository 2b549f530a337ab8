// `benchlog report DB|LOG... [-o report.html] [--experiment NAME]... [--attribute NAME]...
//  [--baseline COLUMN=VALUE --candidate COLUMN=VALUE | --planners A,B] [--facet COLUMN] [--no-downloads]`
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "benchlog/backends.hpp"
#include "benchlog/compare.hpp"
#include "benchlog/report.hpp"
#include "command.hpp"
#include "output.hpp"
#include "scratch.hpp"

namespace {

int run_report( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   namespace cli = benchlog::cli;
   CLI::App app( "Write the plots Planner Arena draws, as one self-contained HTML file (inline SVG, no scripts, opens offline).", "benchlog report" );
   std::vector< std::string > inputs;
   std::string output = "report.html";
   benchlog::report::report_options options;
   app.add_option( "INPUT", inputs, "an SQLite database (ompl_benchmark_statistics, benchlog merge) or one or more logs" )->required();
   app.add_option( "-o,--output", output, "HTML file to write ('-' = standard output)" )->capture_default_str();
   app.add_option( "--experiment", options.experiments, "only this experiment (repeatable)" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--attribute", options.attributes, "only plot this run or progress attribute (repeatable)" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--title", options.title, "page title (default: the database's file name)" );
   std::vector< std::string > baseline;
   std::vector< std::string > candidate;
   std::string planners;
   app.add_option( "--baseline", baseline, "add a comparison section (benchlog compare): the baseline's experiments, COLUMN=VALUE (repeatable)" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--candidate", candidate, "the candidate's experiments of the comparison, COLUMN=VALUE (repeatable)" )->expected( 1 )->allow_extra_args( false )->multi_option_policy( CLI::MultiOptionPolicy::TakeAll );
   app.add_option( "--planners", planners, "A,B: a comparison section of planner A (baseline) against planner B (candidate)" );
   app.add_option( "--facet", options.facet, "an experiments column (a benchmark parameter) or a planner parameter (range): the solve time in one panel per value" );
   app.add_flag( "--pool", options.pool, "pool experiments that share a name but differ in time limit, memory limit, host or parameters (kept apart by default)" );
   bool no_downloads = false;
   app.add_flag( "--no-downloads", no_downloads, "no SVG and CSV download links under the plots (a smaller page)" );
   app.footer( "Exit codes: 0 written, 1 not a benchmark database or unknown --experiment/--attribute, 2 usage, 3 I/O error.\n"
               "Example: benchlog report results.db -o results.html --experiment wall2d" );
   if( const int rc = cli::parse_arguments( app, args, out, err ); rc >= 0 ) {
      return rc;
   }
   options.downloads = !no_downloads;
   // command.hpp's rule: unreadable or a directory 3, not a benchmark database 1 (a missing
   // input the report library says itself: "no such file", 3).
   for( const auto& input : inputs ) {
      std::error_code ec;
      if( !std::filesystem::exists( input, ec ) ) {
         continue;
      }
      if( const int rc = cli::check_input( input, cli::input_kind::log_or_database, "benchlog report", err ); rc >= 0 ) {
         return rc;
      }
   }
   try {
      for( const auto& w : baseline ) {
         options.baseline.push_back( benchlog::compare::parse_condition( w ) );
      }
      for( const auto& w : candidate ) {
         options.candidate.push_back( benchlog::compare::parse_condition( w ) );
      }
   }
   catch( const benchlog::compare::compare_error& e ) {
      err << "benchlog report: error: " << e.what() << '\n';
      return cli::exit_usage;
   }
   if( !planners.empty() ) {
      const auto comma = planners.find( ',' );
      if( comma == std::string::npos || comma == 0 || comma + 1 == planners.size() ) {
         err << "benchlog report: error: --planners takes two planner names: A,B\n";
         return cli::exit_usage;
      }
      options.planners = { planners.substr( 0, comma ), planners.substr( comma + 1 ) };
   }
   try {
      // Logs are merged into a temporary database first (benchlog::compare::load_side).
      cli::scratch temp;
      std::string db_path;
      try {
         const bool database = inputs.size() == 1 && benchlog::compare::is_database( inputs.front() );
         db_path = benchlog::compare::load_side( inputs, database ? std::string() : temp.file( "report.db" ) );
         if( !database && options.title.empty() ) {
            options.title = ( benchlog::storage::is_postgres_target( inputs.front() ) ? benchlog::storage::shown_target( inputs.front() ) : std::filesystem::path( inputs.front() ).filename().string() ) + ( inputs.size() > 1 ? " and " + std::to_string( inputs.size() - 1 ) + " more" : "" );
         }
      }
      catch( const benchlog::compare::compare_error& e ) {
         const std::string message = e.what();
         const auto cut = message.rfind( '\n' );
         err << ( cut == std::string::npos ? std::string() : message.substr( 0, cut + 1 ) ) << "benchlog report: error: " << ( cut == std::string::npos ? message : message.substr( cut + 1 ) ) << '\n';
         return e.error_kind() == benchlog::compare::compare_error::kind::usage ? cli::exit_usage : e.error_kind() == benchlog::compare::compare_error::kind::io ? cli::exit_io : cli::exit_invalid;
      }
      if( output == "-" ) {
         benchlog::report::write_report( db_path, out, options );
         out.flush();
         return out ? cli::exit_ok : cli::exit_io;
      }
      // Write beside the target and rename: a failure never leaves half a report.
      const std::filesystem::path target( output );
      std::error_code same_ec;
      if( std::filesystem::equivalent( target, db_path, same_ec ) ) {
         err << "benchlog report: error: the output '" << output << "' is the database itself\n";
         return cli::exit_usage;
      }
      // The same atomic output as convert and export: removed on failure or a signal,
      // synced, and with the mode of the report it replaces.
      cli::atomic_output file( output, out );
      if( file.ok() ) {
         benchlog::report::write_report( db_path, file.stream(), options );
      }
      if( !file.ok() || !file.commit() ) {
         err << "benchlog report: error: " << file.error() << '\n';
         return cli::exit_io;
      }
      std::error_code size_ec;
      const auto size = std::filesystem::file_size( target, size_ec );
      out << "wrote " << output << " (" << ( size_ec ? 0 : ( size + 1023 ) / 1024 ) << " KB)\n";
      return cli::exit_ok;
   }
   catch( const benchlog::report::report_error& e ) {
      err << "benchlog report: error: " << e.what() << '\n';
      const auto k = e.error_kind();
      return k == benchlog::report::report_error::kind::io ? cli::exit_io : k == benchlog::report::report_error::kind::usage ? cli::exit_usage : cli::exit_invalid;
   }
   catch( const cli::input_failure& f ) {
      err << "benchlog report: error: " << f.message << '\n';
      return f.code;
   }
   catch( const std::bad_alloc& ) {
      err << "benchlog report: error: out of memory\n";
      return cli::exit_io;
   }
}

}  // namespace

BENCHLOG_COMMAND( "report", "write an HTML report with Planner Arena's plots", run_report );
