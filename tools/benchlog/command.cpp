#include "command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <unistd.h>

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
      err << "benchlog: error: unknown command '" << name << "'\n";
      print_usage( err );
      return exit_usage;
   }
   return c->run( std::vector< std::string >( args.begin() + 1, args.end() ), out, err );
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
      err << app.get_name() << ": error: " << e.what() << '\n'
          << "Run '" << app.get_name() << " --help' for usage.\n";
      return exit_usage;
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
