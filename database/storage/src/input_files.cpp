// The files a merge reads a log from (input_files.hpp).
#include "input_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <vector>

#include "sha256.hpp"

namespace benchlog::storage::detail {

bool in_file_mapping( std::string_view input )
{
   if( input.empty() ) {
      return false;
   }
   const auto address = reinterpret_cast< std::uintptr_t >( input.data() );
   if( address % std::uintptr_t( ::sysconf( _SC_PAGESIZE ) ) != 0 ) {
      return false;
   }
   std::ifstream maps( "/proc/self/maps" );
   std::string line;
   while( std::getline( maps, line ) ) {
      unsigned long long start = 0;
      unsigned long long end = 0;
      unsigned long long offset = 0;
      unsigned long long inode = 0;
      char perms[ 8 ] = {};
      char device[ 16 ] = {};
      if( std::sscanf( line.c_str(), "%llx-%llx %7s %llx %15s %llu", &start, &end, perms, &offset, device, &inode ) != 6 ) {
         continue;
      }
      if( address >= start && address < end ) {
         return inode != 0 && perms[ 1 ] != 'w' && address + input.size() <= end + std::uintptr_t( ::sysconf( _SC_PAGESIZE ) );
      }
   }
   return false;
}

bool hash_file( const std::string& path, hash_message& out )
{
   const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC );
   if( fd < 0 ) {
      return false;
   }
   ::posix_fadvise( fd, 0, 0, POSIX_FADV_SEQUENTIAL );
   sha256 h;
   std::vector< char > buffer( 1u << 20 );
   bool ok = true;
   for( ;; ) {
      const ssize_t n = ::read( fd, buffer.data(), buffer.size() );
      if( n < 0 ) {
         if( errno == EINTR ) {
            continue;
         }
         ok = false;
         break;
      }
      if( n == 0 ) {
         break;
      }
      h.update( buffer.data(), std::size_t( n ) );
      out.size += std::uint64_t( n );
   }
   ::close( fd );
   if( ok ) {
      out.sha256 = h.finish_hex();
   }
   return ok;
}

bool cr_line_ends( const std::string& path )
{
   const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC );
   if( fd < 0 ) {
      return false;
   }
   std::vector< char > buffer( 1u << 16 );
   bool cr = false;
   for( std::size_t read_so_far = 0; read_so_far < ( std::size_t( 16 ) << 20 ); ) {
      const ssize_t n = ::read( fd, buffer.data(), buffer.size() );
      if( n < 0 && errno == EINTR ) {
         continue;
      }
      if( n <= 0 ) {
         break;
      }
      const std::string_view chunk( buffer.data(), std::size_t( n ) );
      const std::size_t end = chunk.find_first_of( "\r\n" );
      if( end != std::string_view::npos ) {
         char next = '\0';
         if( chunk[ end ] == '\r' && end + 1 == chunk.size() && ::read( fd, &next, 1 ) != 1 ) {
            next = '\0';
         }
         cr = chunk[ end ] == '\r' && ( end + 1 < chunk.size() ? chunk[ end + 1 ] != '\n' : next != '\n' );
         break;
      }
      read_so_far += std::size_t( n );
   }
   ::close( fd );
   return cr;
}

spooled_stdin::~spooled_stdin()
{
   if( !path.empty() ) {
      ::unlink( path.c_str() );
   }
}

bool spool_stdin( spooled_stdin& spool, hash_message& out )
{
   const char* tmpdir = std::getenv( "TMPDIR" );
   std::string pattern = std::string( tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp" ) + "/benchlog-merge-XXXXXX";
   const int fd = ::mkstemp( pattern.data() );
   if( fd < 0 ) {
      return false;
   }
   spool.path = pattern;
   sha256 h;
   std::vector< char > buffer( 1u << 16 );
   bool ok = true;
   while( std::cin ) {
      std::cin.read( buffer.data(), std::streamsize( buffer.size() ) );
      const auto n = std::size_t( std::cin.gcount() );
      h.update( buffer.data(), n );
      out.size += n;
      for( std::size_t done = 0; done < n; ) {
         const ssize_t w = ::write( fd, buffer.data() + done, n - done );
         if( w < 0 ) {
            ok = false;
            break;
         }
         done += std::size_t( w );
      }
   }
   ::close( fd );
   out.sha256 = h.finish_hex();
   return ok;
}

}  // namespace benchlog::storage::detail
