// benchlog serve ...: runs benchlog-serve, the program beside this one that holds the server
// (its arguments, --help and messages are those of commands/serve.cpp, built into it). The
// server's libraries (cpp-httplib with OpenSSL, librsvg, cairo, pango, glib: 50 shared
// libraries) would otherwise be loaded by every command: linked in, `benchlog --version` took
// 20 ms and 17.8 MB instead of 4 ms and 3.7 MB, and validating a 20 MB log ran at 588 MB/s
// instead of 1,333 MB/s (bench/run_all.sh --old, 2026-12-22).
#ifdef BENCHLOG_SERVE_PROGRAM
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "command.hpp"

namespace benchlog::cli {

namespace {

int serve_program( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   std::error_code ec;
   const std::filesystem::path self = std::filesystem::read_symlink( "/proc/self/exe", ec );
   const std::string program = ( ec ? std::filesystem::path( BENCHLOG_SERVE_PROGRAM ) : self.parent_path() / BENCHLOG_SERVE_PROGRAM ).string();
   std::vector< std::string > words{ program, "serve" };
   words.insert( words.end(), args.begin(), args.end() );
   std::vector< char* > argv;
   for( std::string& w : words ) {
      argv.push_back( w.data() );
   }
   argv.push_back( nullptr );
   out.flush();
   err.flush();
   std::cout.flush();
   std::cerr.flush();
   ::execv( program.c_str(), argv.data() );
   throw error( error::kind::io, "cannot run " + program + ": " + std::strerror( errno ) );
}

}  // namespace

BENCHLOG_COMMAND( "serve", "Explore a benchmark database in the browser (plots, downloads, uploads)", serve_program );

}  // namespace benchlog::cli
#endif
