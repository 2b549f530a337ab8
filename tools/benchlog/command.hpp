// The `benchlog` subcommands. Each lives in commands/<name>.cpp, registers itself
// with BENCHLOG_COMMAND and is testable through run(args, out, err).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace benchlog::cli {

// Exit codes of every subcommand (spec/errors.md, "Exit codes").
enum exit_code : int {
   exit_ok = 0,
   exit_invalid = 1,    // an input is invalid, a log was rejected, a check found changes
   exit_usage = 2,      // bad command line
   exit_io = 3,         // cannot read or write a file or database (read-only, disk full, corrupt)
};

using run_function = int ( * )( const std::vector< std::string >& args, std::ostream& out, std::ostream& err );

struct command {
   const char* name;
   const char* summary;
   run_function run;
};

const std::vector< command >& commands();
const command* find_command( const std::string& name );

struct registrar {
   explicit registrar( command c );
};

#define BENCHLOG_COMMAND( NAME, SUMMARY, FUNCTION ) \
   static const ::benchlog::cli::registrar benchlog_registrar_##FUNCTION{ ::benchlog::cli::command{ NAME, SUMMARY, &FUNCTION } }

// `benchlog ARGS...`: dispatches to a subcommand (args excludes the program name).
int run( const std::vector< std::string >& args, std::ostream& out, std::ostream& err );

// Parses args (without the subcommand name) into app. Returns -1 to go on, or the
// exit code to return at once (0 after --help, exit_usage after an error).
int parse_arguments( CLI::App& app, const std::vector< std::string >& args, std::ostream& out, std::ostream& err );

// True when the stream is std::cerr/std::cout attached to a terminal.
bool is_terminal( std::ostream& stream );

}  // namespace benchlog::cli
