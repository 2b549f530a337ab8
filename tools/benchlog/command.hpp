// The `benchlog` subcommands. Each lives in commands/<name>.cpp, registers itself
// with BENCHLOG_COMMAND and is testable through run(args, out, err).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "benchlog/diagnostic.hpp"
#include "benchlog/error.hpp"
#include "cli_text.hpp"

namespace CLI {
class App;
}

namespace benchlog::storage {
class database_error;
}

namespace benchlog::cli {

// Exit codes of every subcommand (spec/errors.md, "Exit codes").
enum exit_code : int {
   exit_ok = 0,
   exit_invalid = 1,    // an input is invalid, a log was rejected, a check found changes
   exit_usage = 2,      // bad command line
   exit_io = 3,         // cannot read or write a file or database (read-only, disk full, corrupt)
};

// The one rule from what went wrong to the exit code, for every command (README,
// "Commands"; spec/errors.md, "Exit codes"):
//   a bad command line (unknown command or option, a bad option value)        -> 2
//   an input that is missing, unreadable, or a directory where a file is read,
//   or an output or database that cannot be written                            -> 3
//   an input that is read but is not what the command takes (not a log, not a
//   benchmark database, binary data), an invalid or rejected log, a regression -> 1
enum class failure {
   usage,                // 2
   missing,              // 3
   unreadable,           // 3
   directory,            // 3 (where the command reads a file)
   io,                   // 3: a read or write that failed midway, a database failure
   not_a_log,            // 1
   not_a_database,       // 1: not SQLite, or SQLite without the benchmark tables
   binary,               // 1: binary data where text is read (E003)
   invalid,              // 1: an invalid or rejected log, a regression, a check that found changes
};
error::kind kind_of( failure f ) noexcept;

// The one mapping of what went wrong to the exit code: usage 2, io 3, invalid 1.
// A command lets a library's benchlog::error propagate: run() prints it
// ("benchlog NAME: error: MESSAGE") and returns this code. Where a command adds
// context, it throws benchlog::error( e.error_kind(), context + e.what() ).
int exit_code_for( error::kind k ) noexcept;
int exit_code_for( failure f ) noexcept;

// A database target's failure, for a command to throw: "TARGET: message" (a
// PostgreSQL password shown as ***), of the same kind; postgres_unavailable names
// the target already and is passed on as it is.
error target_error( const std::string& target, const storage::database_error& e );

// A log's worst diagnostic as a failure: E001 (cannot be read) is I/O, E003 binary,
// any other error invalid input.
failure failure_of( const diagnostic& d ) noexcept;
int exit_code_for( const diagnostic& d ) noexcept;

// What a command reads from an input path.
enum class input_kind { log, database, log_or_database };

// Checks an input before a command reads it, by the rule above: a path that is
// missing, unreadable or a directory; for a database, a file that is not SQLite
// or an SQLite file without the benchmark tables (its layout is unknown); for a
// log, binary data. Prints "PROGRAM: error: PATH: why" and returns the exit code,
// or -1 when the command may read it ("-" and PostgreSQL URLs always may).
int check_input( const std::string& path, input_kind kind, const char* program, std::ostream& err );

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

// "PROGRAM: error: MESSAGE" on err; a diagnostic before the message's last line (a
// log that fails validation) is printed as it is. Nothing for an empty message.
void print_error( const std::string& program, const std::string& message, std::ostream& err );
// The same for e, returning its exit code: what run() does with an error out of a
// command, for a command that goes on with its next input after one failed.
int print_error( const std::string& program, const error& e, std::ostream& err );

// `benchlog ARGS...`: dispatches to a subcommand (args excludes the program name);
// a benchlog::error (or std::bad_alloc, io) out of it becomes its exit code.
int run( const std::vector< std::string >& args, std::ostream& out, std::ostream& err );

// Parses args (without the subcommand name) into app. Returns -1 to go on, or the
// exit code to return at once (0 after --help, exit_usage after an error).
int parse_arguments( CLI::App& app, const std::vector< std::string >& args, std::ostream& out, std::ostream& err );

// True when the stream is std::cerr/std::cout attached to a terminal.
bool is_terminal( std::ostream& stream );

}  // namespace benchlog::cli
