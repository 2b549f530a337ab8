// A temporary folder for the databases `compare` and `report` make from logs
// (benchlog::compare::load_side): removed with everything in it, also on SIGINT.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "output.hpp"

namespace benchlog::cli {

// A folder for the databases made from logs; removed with everything in it.
class scratch {
public:
   scratch()
   {
      std::string pattern = ( std::filesystem::temp_directory_path() / "benchlog-compare-XXXXXX" ).string();
      if( ::mkdtemp( pattern.data() ) == nullptr ) {
         throw error( error::kind::io, "cannot create a temporary folder in " + std::filesystem::temp_directory_path().string() );
      }
      m_path = pattern;
   }
   ~scratch()
   {
      std::error_code ec;
      std::filesystem::remove_all( m_path, ec );
   }
   scratch( const scratch& ) = delete;
   scratch& operator=( const scratch& ) = delete;

   std::string file( const std::string& name )
   {
      const std::string path = ( std::filesystem::path( m_path ) / name ).string();
      m_guards.push_back( std::make_unique< removed_on_interrupt >( path, true ) );
      return path;
   }

private:
   std::string m_path;
   std::vector< std::unique_ptr< removed_on_interrupt > > m_guards;
};

}  // namespace benchlog::cli
