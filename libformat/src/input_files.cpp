#include "input_files.hpp"

#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace benchlog::detail {

namespace {

[[noreturn]] void fail( int error, const std::string& what )
{
   throw std::system_error( error, std::system_category(), what );
}

}  // namespace

mapped_file::mapped_file( const std::string& path )
{
   const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC );
   if( fd < 0 ) {
      fail( errno, "open " + path );
   }
   try {
      map( fd, path );
   }
   catch( ... ) {
      ::close( fd );
      throw;
   }
   ::close( fd );
}

mapped_file::mapped_file( int fd, const std::string& name )
{
   map( fd, name );
}

void mapped_file::map( int fd, const std::string& path )
{
   struct stat st{};
   if( ::fstat( fd, &st ) != 0 ) {
      fail( errno, "fstat " + path );
   }
   m_size = std::size_t( st.st_size );
   if( m_size > 0 ) {
      // Populating the mapping at once saves a page fault per page, but makes the whole log
      // resident at once: only up to 32 MiB, so that a merge, which releases the pages behind
      // it (storage's reader), stays flat in memory on bigger logs (bench/merge_big_vs_reference.sh:
      // 91 MiB for the 79 MB log with the whole file populated).
      constexpr std::size_t populate_limit = std::size_t( 32 ) << 20;
      const int flags = MAP_PRIVATE | ( m_size <= populate_limit ? MAP_POPULATE : 0 );
      void* p = ::mmap( nullptr, m_size, PROT_READ, flags, fd, 0 );
      if( p == MAP_FAILED ) {
         fail( errno, "mmap " + path );
      }
      m_data = static_cast< const char* >( p );
   }
}

mapped_file::~mapped_file()
{
   if( m_data != nullptr ) {
      ::munmap( const_cast< char* >( m_data ), m_size );
   }
}

temp_file::temp_file( const char* stem )
{
   const char* tmpdir = std::getenv( "TMPDIR" );
   path = std::string( tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp" ) + "/" + stem + "-XXXXXX";
   fd = ::mkstemp( path.data() );
   if( fd >= 0 ) {
      ::unlink( path.c_str() );
   }
}

temp_file::~temp_file()
{
   if( fd >= 0 ) {
      ::close( fd );
   }
}

bool temp_file::write( const char* data, std::size_t size )
{
   for( std::size_t done = 0; done < size; ) {
      const ssize_t w = ::write( fd, data + done, size - done );
      if( w < 0 && errno == EINTR ) {
         continue;
      }
      if( w <= 0 ) {
         return false;
      }
      done += std::size_t( w );
   }
   return true;
}

}  // namespace benchlog::detail
