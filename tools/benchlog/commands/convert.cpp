// benchlog convert INPUT [--to log|json|jsonl|csv] [--table T] [--from log|json] [-o OUT]:
// a log (or its JSON document) written as a log in OMPL's layout, as the JSON
// document (spec/json.md), as JSON Lines, or as CSV tables (spec/csv.md).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <unistd.h>

#include "benchlog/convert.hpp"
#include "command.hpp"
#include "output.hpp"

namespace benchlog::cli {

namespace {

// Output that appears whole or not at all: a file through atomic_output, standard
// output through a temporary file copied out on success (a streamed conversion
// finds an invalid log only at its end).
class whole_output {
public:
   whole_output( const std::string& path, std::ostream& standard_output ) : m_stdout( &standard_output )
   {
      if( path != "-" ) {
         m_file = std::make_unique< atomic_output >( path, standard_output );
         return;
      }
      const char* tmpdir = std::getenv( "TMPDIR" );
      std::string pattern = std::string( tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp" ) + "/benchlog-out-XXXXXX";
      const int fd = ::mkstemp( pattern.data() );
      if( fd < 0 ) {
         m_error = std::string( "cannot create a temporary file: " ) + std::strerror( errno );
         return;
      }
      ::close( fd );
      m_spool = pattern;
      m_spool_guard = std::make_unique< removed_on_interrupt >( m_spool );
      m_file = std::make_unique< atomic_output >( m_spool, standard_output );
   }
   ~whole_output()
   {
      if( !m_spool.empty() ) {
         std::remove( m_spool.c_str() );
      }
   }
   whole_output( const whole_output& ) = delete;
   whole_output& operator=( const whole_output& ) = delete;

   bool ok() const { return m_file != nullptr && m_file->ok(); }
   std::string error() const { return m_file != nullptr ? m_file->error() : m_error; }
   std::ostream& stream() { return m_file->stream(); }

   bool commit()
   {
      if( !m_file->commit() ) {
         return false;
      }
      if( m_spool.empty() ) {
         return true;
      }
      std::ifstream in( m_spool, std::ios::binary );
      *m_stdout << in.rdbuf();
      m_stdout->flush();
      if( !*m_stdout ) {
         m_error = "cannot write to standard output";
         m_file.reset();
         return false;
      }
      return true;
   }

private:
   std::ostream* m_stdout;
   std::unique_ptr< atomic_output > m_file;
   std::string m_spool;
   std::unique_ptr< removed_on_interrupt > m_spool_guard;   // SIGINT removes the spool too
   std::string m_error;
};

int run_convert( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Convert a log to another representation.", "benchlog convert" );
   std::string input;
   std::string target = "log";
   std::string source;
   std::string table_name;
   std::string output = "-";
   bool normalize = false;
   std::string nonfinite;
   app.add_option( "INPUT", input, "log or JSON document ('-' for standard input)" )->required();
   app.add_option( "--to", target, "target format (default: log)" )->check( CLI::IsMember( { "log", "json", "jsonl", "csv" } ) );
   app.add_option( "--from", source, "input format (default: detected from the content)" )->check( CLI::IsMember( { "log", "json" } ) );
   app.add_option( "--table", table_name, "CSV table (default: runs)" )->check( CLI::IsMember( { "runs", "progress", "experiments", "planners" } ) );
   app.add_option( "-o,--output", output, "output file ('-' for standard output)" );
   app.add_flag( "--normalize", normalize, "write OMPL's layout exactly: LF line ends, final newline, '; ' after every value" );
   app.add_option( "--nonfinite", nonfinite, "NaN and infinity in csv/jsonl: name (csv default: NaN, inf, -inf), overflow (NaN, 1e999, -1e999: for DuckDB) or null (jsonl default)" )->check( CLI::IsMember( { "name", "overflow", "null" } ) );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   if( !nonfinite.empty() && target != "csv" && target != "jsonl" ) {
      err << "benchlog convert: error: --nonfinite needs --to csv or --to jsonl\n";
      return exit_usage;
   }
   if( !table_name.empty() && target != "csv" ) {
      err << "benchlog convert: error: --table needs --to csv\n";
      return exit_usage;
   }
   convert_options options;
   options.table = csv::table_from_string( table_name ).value_or( csv::table::runs );
   options.nonfinite = nonfinite_form_from_string( nonfinite );
   options.normalize = normalize;
   if( !source.empty() ) {
      options.from_json = source == "json";
   }

   // The steps are benchlog::convert's (benchlog/convert.hpp), as Python's convert().
   std::optional< whole_output > file;
   const convert_result result = convert( input, *convert_format_from_string( target ), options, [ & ]() -> std::ostream* {
      file.emplace( output, out );
      return file->ok() ? &file->stream() : nullptr;
   } );
   if( result.output_failed ) {
      err << "benchlog convert: error: " << file->error() << '\n';
      return exit_io;
   }
   if( !result.diagnostics.empty() ) {
      for( const auto& d : result.diagnostics ) {
         err << format_text( d );
      }
      // 3 when the input cannot be read (E001), else 1.
      return exit_code_for( result.diagnostics.front() );
   }
   if( !file->commit() ) {
      err << "benchlog convert: error: " << file->error() << '\n';
      return exit_io;
   }
   return exit_ok;
}

}  // namespace

BENCHLOG_COMMAND( "convert", "convert a log to JSON, JSON Lines, CSV or back to a log", run_convert );

}  // namespace benchlog::cli
