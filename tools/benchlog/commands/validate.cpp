// benchlog validate [--strict] [--format text|json] [--dialect NAME] [-j N] LOG...
#include <CLI/CLI.hpp>
#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>

#include "benchlog/inputs.hpp"
#include "benchlog/validator.hpp"
#include "command.hpp"
#include "parallel.hpp"
#include "progress_bar.hpp"

namespace benchlog::cli {

namespace {

int run_validate( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Check benchmark logs against the format (spec/format.md) and report every problem.", "benchlog validate" );
   std::vector< std::string > files;
   bool strict = false;
   bool quiet = false;
   std::string format = "text";
   std::string dialect_name;
   app.add_option( "LOG", files, "log files ('-' for standard input); a directory stands for its *.log files, sorted by name" )->required();
   app.add_flag( "--strict", strict, "treat warnings as errors" );
   app.add_option( "--format", format, "output format" )->check( CLI::IsMember( { "text", "json" } ) );
   app.add_option( "--dialect", dialect_name, "skip detection: ompl, moveit-legacy-setup, moveit-legacy, moveit-legacy-start, moveit, moveit2, robowflex, moveit-benchmark-suite" );
   app.add_flag( "-q,--quiet", quiet, "print errors only, no warnings and no summary" );
   std::size_t jobs = default_jobs();
   app.add_option( "-j,--jobs", jobs, "logs validated at once (default: the number of cores); the output is in the order of the arguments" )->check( CLI::Range( std::size_t( 1 ), std::numeric_limits< std::size_t >::max() ) );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   validate_options options;
   options.strict = strict;
   if( !dialect_name.empty() ) {
      options.force_dialect = dialect_from_string( dialect_name );
      if( !options.force_dialect || *options.force_dialect == dialect::unknown ) {
         err << "benchlog validate: error: unknown dialect '" << dialect_name << "'\n";
         return exit_usage;
      }
   }

   // Directories: their *.log files (benchlog/inputs.hpp), said on stderr.
   const expanded_inputs inputs = input_files( files );
   for( const auto& note : inputs.notes ) {
      err << note << '\n';
   }
   for( const auto& e : inputs.errors ) {
      err << "benchlog validate: error: " << e << '\n';
   }
   files = inputs.files;
   int status = inputs.errors.empty() ? exit_ok : exit_io;

   std::size_t invalid = 0;
   std::size_t errors = 0;
   std::size_t warnings = 0;
   nlohmann::ordered_json json_files = nlohmann::ordered_json::array();
   std::string json_diagnostics;
   progress_bar bar( err, files.size(), "logs" );
   const auto validate_one = [ & ]( std::size_t i ) { return validate_file( files[ i ], options ); };
   const auto print_one = [ & ]( std::size_t i, const validation_report& report ) {
      // The bar is cleared only for a line to print: a redraw per log would flicker.
      const bool prints = format != "json" && ( !quiet || report.dropped > 0 || std::any_of( report.diagnostics.begin(), report.diagnostics.end(), []( const diagnostic& d ) { return d.is_error(); } ) );
      if( prints ) {
         bar.clear();
      }
      invalid += report.valid() ? 0 : 1;
      if( const diagnostic* first = report.first_error() ) {
         status = std::max( status, exit_code_for( *first ) );   // E001 (cannot be read) is I/O: 3
      }
      else if( !report.valid() ) {
         status = std::max( status, int( exit_invalid ) );
      }
      errors += report.errors;
      warnings += report.warnings;
      if( format == "json" ) {
         json_files.push_back( { { "file", report.file }, { "valid", report.valid() }, { "dialect", to_string( report.detected ) }, { "errors", report.errors }, { "warnings", report.warnings }, { "dropped", report.dropped }, { "planners", report.planners }, { "runs", report.runs } } );
         for( const auto& d : report.diagnostics ) {
            json_diagnostics += json_diagnostics.empty() ? "" : ",";
            json_diagnostics += format_json_object( d );
         }
         bar.advance( i + 1 );
         return;
      }
      for( const auto& d : report.diagnostics ) {
         if( !quiet || d.is_error() ) {
            err << format_text( d );
         }
      }
      if( report.dropped > 0 ) {
         err << report.file << ": note: " << count( report.dropped, "more diagnostic", "more diagnostics" ) << " not shown\n";
      }
      if( !quiet ) {
         out << report.file << ": " << ( report.valid() ? "valid" : "invalid" ) << " (" << to_string( report.detected ) << ", " << count( report.planners, "planner", "planners" ) << ", " << count( report.runs, "run", "runs" ) << ", " << count( report.errors, "error", "errors" ) << ", " << count( report.warnings, "warning", "warnings" ) << ")\n";
      }
      bar.advance( i + 1 );
   };
   for_each_in_order< validation_report >( files.size(), jobs, validate_one, print_one );
   bar.clear();
   if( format == "json" ) {
      out << "{\"valid\":" << ( invalid == 0 ? "true" : "false" ) << ",\"files\":" << json_files.dump() << ",\"diagnostics\":[" << json_diagnostics << "]}\n";
   }
   else if( !quiet && files.size() > 1 ) {
      out << count( files.size(), "log", "logs" ) << ": " << files.size() - invalid << " valid, " << invalid << " invalid; " << count( errors, "error", "errors" ) << ", " << count( warnings, "warning", "warnings" ) << '\n';
   }
   return status;
}

}  // namespace

BENCHLOG_COMMAND( "validate", "check logs against the format and report every problem", run_validate );

}  // namespace benchlog::cli
