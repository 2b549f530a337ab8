// benchlog convert INPUT --to log [-o OUT]: the log written back in OMPL's layout.
// (JSON, JSON Lines and CSV targets: see converters/json and converters/csv.)
#include <CLI/CLI.hpp>
#include <ostream>

#include "benchlog/document.hpp"
#include "benchlog/writer.hpp"
#include "command.hpp"
#include "output.hpp"

namespace benchlog::cli {

namespace {

int run_convert( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Convert a log to another representation.", "benchlog convert" );
   std::string input;
   std::string target = "log";
   std::string output = "-";
   bool normalize = false;
   app.add_option( "INPUT", input, "log file ('-' for standard input)" )->required();
   app.add_option( "--to", target, "target format" )->check( CLI::IsMember( { "log" } ) );
   app.add_option( "-o,--output", output, "output file ('-' for standard output)" );
   app.add_flag( "--normalize", normalize, "write OMPL's layout exactly: LF line ends, final newline, '; ' after every value" );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   const read_result read = read_file( input );
   for( const auto& d : read.report.diagnostics ) {
      if( d.is_error() ) {
         err << format_text( d );
      }
   }
   if( !read.report.valid() ) {
      return read.report.diagnostics.empty() || read.report.diagnostics.front().id != code::io_error ? exit_invalid : exit_invalid;
   }
   atomic_output file( output, out );
   if( !file.ok() ) {
      err << "benchlog convert: error: " << file.error() << '\n';
      return exit_io;
   }
   write_options options;
   options.keep_layout = !normalize;
   write_log( read.doc, file.stream(), options );
   if( !file.commit() ) {
      err << "benchlog convert: error: " << file.error() << '\n';
      return exit_io;
   }
   return exit_ok;
}

}  // namespace

BENCHLOG_COMMAND( "convert", "convert a log to JSON, JSON Lines, CSV or back to a log", run_convert );

}  // namespace benchlog::cli
