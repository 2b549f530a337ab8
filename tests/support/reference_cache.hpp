// The reference's results kept by what they depend on, in the folder named by
// BENCHLOG_REFERENCE_CACHE (scripts/setup.sh sets one for the ordinary and the
// sanitizer pass). ompl_benchmark_statistics's database, output and status are a
// function of the script, its options and the logs (paths and bytes), so the
// sanitizer pass compares benchlog with what the ordinary pass had the script
// build, instead of running the Python script again, and suites that each build
// the same reference databases build them once. Unset, the script runs every time.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace benchlog::test {

class reference_cache {
public:
   struct result {
      int status = 0;
      std::string out;
      std::string err;
   };

   reference_cache( const std::filesystem::path& script, const std::vector< std::string >& options, const std::vector< std::filesystem::path >& logs )
   {
      const char* dir = std::getenv( "BENCHLOG_REFERENCE_CACHE" );
      if( dir == nullptr || *dir == '\0' ) {
         return;
      }
      std::uint64_t h = 14695981039346656037u;   // FNV-1a, 64 bits
      const auto add = [ &h ]( const std::string& bytes ) {
         for( const unsigned char c : bytes ) {
            h = ( h ^ c ) * 1099511628211u;
         }
         h = ( h ^ 0xFFu ) * 1099511628211u;   // ends each piece: 0xFF is in no path or option
      };
      add( slurp( script ) );
      for( const auto& o : options ) {
         add( o );
      }
      for( const auto& l : logs ) {
         add( l.string() );
         add( slurp( l ) );
      }
      char key[ 17 ];
      std::snprintf( key, sizeof( key ), "%016llx", static_cast< unsigned long long >( h ) );
      std::error_code ec;
      std::filesystem::create_directories( dir, ec );
      m_base = std::filesystem::path( dir ) / key;
   }

   // The kept result, with its database (if the script made one) copied to db.
   std::optional< result > find( const std::filesystem::path& db ) const
   {
      if( m_base.empty() || !std::filesystem::exists( with( ".status" ) ) ) {
         return std::nullopt;
      }
      result r;
      r.status = std::atoi( slurp( with( ".status" ) ).c_str() );
      r.out = slurp( with( ".out" ) );
      r.err = slurp( with( ".err" ) );
      std::error_code ec;
      std::filesystem::remove( db, ec );
      if( std::filesystem::exists( with( ".db" ) ) ) {
         std::filesystem::copy_file( with( ".db" ), db );
      }
      return r;
   }

   // Keeps a result; the status file, renamed into place last, says the entry is
   // whole. A timeout (124) says how busy the machine was, not what the logs are.
   void keep( int status, const std::string& out, const std::string& err, const std::filesystem::path& db ) const
   {
      if( m_base.empty() || status == 124 ) {
         return;
      }
      const std::string temp = "." + std::to_string( ::getpid() ) + ".tmp";
      std::error_code ec;
      if( std::filesystem::exists( db ) ) {
         std::filesystem::copy_file( db, with( ".db" + temp ), std::filesystem::copy_options::overwrite_existing, ec );
         std::filesystem::rename( with( ".db" + temp ), with( ".db" ), ec );
      }
      const std::pair< const char*, const std::string* > parts[] = { { ".out", &out }, { ".err", &err } };
      for( const auto& [ suffix, text ] : parts ) {
         std::ofstream( with( suffix + temp ), std::ios::binary ) << *text;
         std::filesystem::rename( with( suffix + temp ), with( suffix ), ec );
      }
      std::ofstream( with( ".status" + temp ) ) << status;
      std::filesystem::rename( with( ".status" + temp ), with( ".status" ), ec );
   }

private:
   static std::string slurp( const std::filesystem::path& p )
   {
      std::ifstream in( p, std::ios::binary );
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
   }
   std::filesystem::path with( const std::string& suffix ) const { return m_base.string() + suffix; }

   std::filesystem::path m_base;
};

}  // namespace benchlog::test
