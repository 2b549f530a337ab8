#include "command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include "benchlog/sqlite_connection.hpp"
#include <sys/stat.h>
#include <unistd.h>

#include "benchlog/inputs.hpp"
#include "benchlog/migrate.hpp"
#include "benchlog/backends.hpp"

namespace benchlog::cli {

namespace {

std::vector< command >& registry()
{
   static std::vector< command > all;
   return all;
}

}  // namespace

registrar::registrar( command c )
{
   auto& all = registry();
   all.insert( std::upper_bound( all.begin(), all.end(), c, []( const command& a, const command& b ) { return std::string( a.name ) < b.name; } ), c );
}

const std::vector< command >& commands()
{
   return registry();
}

const command* find_command( const std::string& name )
{
   for( const auto& c : registry() ) {
      if( name == c.name ) {
         return &c;
      }
   }
   return nullptr;
}

namespace {

void print_usage( std::ostream& out )
{
   out << "usage: benchlog <command> [options] ...\n\n"
          "Validate, merge and convert OMPL benchmark logs.\n\ncommands:\n";
   for( const auto& c : commands() ) {
      out << "  " << c.name << std::string( c.name[ 0 ] ? 12 - std::min< std::size_t >( 11, std::char_traits< char >::length( c.name ) ) : 1, ' ' ) << c.summary << '\n';
   }
   out << "\nRun 'benchlog <command> --help' for the options of a command.\n";
}

}  // namespace

int run( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   if( args.empty() ) {
      print_usage( err );
      return exit_usage;
   }
   const auto& name = args.front();
   if( name == "-h" || name == "--help" || name == "help" ) {
      print_usage( out );
      return exit_ok;
   }
   if( name == "--version" ) {
      out << "benchlog " << BENCHLOG_VERSION << '\n';
      return exit_ok;
   }
   const command* c = find_command( name );
   if( c == nullptr ) {
      std::vector< std::string > names;
      for( const auto& known : commands() ) {
         names.push_back( known.name );
      }
      const std::string guess = closest( name, names );
      err << "benchlog: error: unknown command '" << name << "'" << ( guess.empty() ? "" : "; did you mean '" + guess + "'?" ) << "\n";
      if( guess.empty() ) {
         print_usage( err );
      }
      else {
         err << "Run 'benchlog --help' for the commands.\n";
      }
      return exit_usage;
   }
   const std::string program = std::string( "benchlog " ) + c->name;
   try {
      return c->run( std::vector< std::string >( args.begin() + 1, args.end() ), out, err );
   }
   catch( const error& e ) {
      return print_error( program, e, err );
   }
   catch( const std::bad_alloc& ) {
      err << program << ": error: out of memory\n";
      return exit_io;
   }
}

void print_error( const std::string& program, const std::string& message, std::ostream& err )
{
   if( message.empty() ) {
      return;
   }
   const auto cut = message.rfind( '\n' );
   err << ( cut == std::string::npos ? std::string() : message.substr( 0, cut + 1 ) ) << program << ": error: " << ( cut == std::string::npos ? message : message.substr( cut + 1 ) ) << '\n';
}

int print_error( const std::string& program, const error& e, std::ostream& err )
{
   print_error( program, e.what(), err );
   return exit_code_for( e.error_kind() );
}

int parse_arguments( CLI::App& app, const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   // CLI11 consumes the vector from the back.
   std::vector< std::string > reversed( args.rbegin(), args.rend() );
   try {
      app.parse( reversed );
   }
   catch( const CLI::CallForHelp& ) {
      out << app.help();
      return exit_ok;
   }
   catch( const CLI::CallForAllHelp& ) {
      out << app.help( "", CLI::AppFormatMode::All );
      return exit_ok;
   }
   catch( const CLI::ParseError& e ) {
      err << app.get_name() << ": error: " << parse_error_message( app, e ) << '\n'
          << "Run '" << app.get_name() << " --help' for usage.\n";
      return exit_usage;
   }
   return -1;
}

int exit_code_for( error::kind k ) noexcept
{
   switch( k ) {
      case error::kind::usage:
         return exit_usage;
      case error::kind::io:
         return exit_io;
      case error::kind::invalid:
         break;
   }
   return exit_invalid;
}

error target_error( const std::string& target, const storage::database_error& e )
{
   if( dynamic_cast< const storage::postgres_unavailable* >( &e ) != nullptr ) {
      return e;
   }
   return error( e.error_kind(), storage::shown_target( target ) + ": " + e.what() );
}

error::kind kind_of( failure f ) noexcept
{
   switch( f ) {
      case failure::usage:
         return error::kind::usage;
      case failure::missing:
      case failure::unreadable:
      case failure::directory:
      case failure::io:
         return error::kind::io;
      case failure::not_a_log:
      case failure::not_a_database:
      case failure::binary:
      case failure::invalid:
         break;
   }
   return error::kind::invalid;
}

int exit_code_for( failure f ) noexcept
{
   return exit_code_for( kind_of( f ) );
}

failure failure_of( const diagnostic& d ) noexcept
{
   switch( d.id ) {
      case code::io_error:
         // The JSON reader reports its syntax errors as E001 too, with a position.
         return d.pos.line == 0 ? failure::io : failure::invalid;
      case code::binary_input:
         return failure::binary;
      default:
         return failure::invalid;
   }
}

int exit_code_for( const diagnostic& d ) noexcept
{
   return exit_code_for( failure_of( d ) );
}

int check_input( const std::string& path, input_kind kind, const char* program, std::ostream& err )
{
   if( path == "-" || storage::is_postgres_target( path ) ) {
      return -1;
   }
   const auto fail = [ & ]( failure f, const std::string& why ) {
      err << program << ": error: " << path << ": " << why << '\n';
      return exit_code_for( f );
   };
   struct stat st {};
   if( ::stat( path.c_str(), &st ) != 0 ) {
      const int error = errno;
      return fail( error == ENOENT ? failure::missing : failure::unreadable, std::strerror( error ) );
   }
   if( S_ISDIR( st.st_mode ) ) {
      return fail( failure::directory, kind == input_kind::log ? "is a directory (give its logs: DIR/*.log)" : "is a directory, not a database file" );
   }
   if( const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC ); fd >= 0 ) {
      ::close( fd );
   }
   else {
      return fail( failure::unreadable, std::strerror( errno ) );
   }
   if( !S_ISREG( st.st_mode ) ) {
      return -1;   // a pipe or a device: read as it comes
   }
   const bool sqlite = benchlog::migrate::is_sqlite_file( path );
   if( kind == input_kind::database && !sqlite ) {
      const auto binary = detect_binary_file( path );
      return fail( failure::not_a_database, "not an SQLite database" + ( binary ? " but " + binary->what : st.st_size == 0 ? std::string( " but an empty file" ) : std::string( " (a log? `benchlog merge -d DB LOG` makes a database of logs)" ) ) );
   }
   if( sqlite && kind != input_kind::log ) {
      // The two tables every reader of a benchmark database needs; the rest (enums,
      // progress, the layout's details) is for the command to judge.
      // Opened as every reader opens a stranger's file (the one SQLite layer).
      int tables = -1;
      try {
         const sqlite::connection db( path, sqlite::untrusted_read_only() );
         tables = int( sqlite::has_table( db.get(), "experiments" ) ) + int( sqlite::has_table( db.get(), "runs" ) );
      }
      catch( const std::exception& ) {   // unreadable or locked: for the command to report
      }
      if( tables >= 0 && tables < 2 ) {   // -1: unreadable or locked, for the command to report
         return fail( failure::not_a_database, "an SQLite database, but not a benchmark database layout that benchlog knows (no table experiments and runs)" );
      }
   }
   return -1;
}

bool is_terminal( std::ostream& stream )
{
   if( &stream == &std::cerr || &stream == &std::clog ) {
      return isatty( STDERR_FILENO ) != 0;
   }
   if( &stream == &std::cout ) {
      return isatty( STDOUT_FILENO ) != 0;
   }
   return false;
}

}  // namespace benchlog::cli
