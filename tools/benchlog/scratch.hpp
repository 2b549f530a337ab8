// Temporary files for the databases `compare` and `report` make from logs
// (benchlog::compare::load_side): removed with their journals at the end, also on SIGINT.
#pragma once

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "command.hpp"
#include "output.hpp"

namespace benchlog::cli {

// Files straight in $TMPDIR, each under a name of its own (mkstemps), not a folder: the
// signal handler of removed_on_interrupt can only unlink, so a folder was left behind by
// every interrupted compare.
class scratch {
public:
   scratch() = default;
   ~scratch()
   {
      // Before the guards go (members end after this body): a signal meanwhile still removes them.
      for( const auto& path : m_paths ) {
         for( const char* suffix : { "", "-journal", "-wal", "-shm" } ) {
            ::unlink( ( path + suffix ).c_str() );
         }
      }
   }
   scratch( const scratch& ) = delete;
   scratch& operator=( const scratch& ) = delete;

   std::string file( const std::string& name )
   {
      std::error_code ec;
      const std::filesystem::path folder = std::filesystem::temp_directory_path( ec );
      std::string path = ( folder / ( "benchlog-compare-XXXXXX-" + name ) ).string();
      // Made and registered with the signals held: an interrupt between the two would leave it.
      sigset_t held;
      sigset_t previous;
      sigemptyset( &held );
      for( const int s : { SIGINT, SIGTERM, SIGHUP } ) {
         sigaddset( &held, s );
      }
      ::sigprocmask( SIG_BLOCK, &held, &previous );
      const int fd = ::mkstemps( path.data(), static_cast< int >( name.size() ) + 1 );
      if( fd >= 0 ) {
         ::close( fd );
         m_paths.push_back( path );
         m_guards.push_back( std::make_unique< removed_on_interrupt >( path, true ) );
      }
      ::sigprocmask( SIG_SETMASK, &previous, nullptr );
      if( fd < 0 ) {
         throw error( error::kind::io, "cannot create a temporary file in " + folder.string() );
      }
      return path;
   }

private:
   std::vector< std::string > m_paths;
   std::vector< std::unique_ptr< removed_on_interrupt > > m_guards;
};

}  // namespace benchlog::cli
