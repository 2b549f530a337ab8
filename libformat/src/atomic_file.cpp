#include "benchlog/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace benchlog::detail {

namespace {

std::filesystem::path directory_of( const std::string& path )
{
   const std::filesystem::path p( path );
   return p.has_parent_path() ? p.parent_path() : std::filesystem::path( "." );
}

}  // namespace

unsigned mode_for( const std::string& target )
{
   struct stat st {};
   if( ::stat( target.c_str(), &st ) == 0 && S_ISREG( st.st_mode ) ) {
      return st.st_mode & 07777;
   }
   std::ifstream status( "/proc/self/status" );
   for( std::string line; std::getline( status, line ); ) {
      if( line.rfind( "Umask:", 0 ) == 0 ) {
         return 0666 & ~unsigned( std::strtoul( line.c_str() + 6, nullptr, 8 ) );
      }
   }
   const mode_t mask = ::umask( 0 );
   ::umask( mask );
   return 0666 & ~unsigned( mask );
}

atomic_file::atomic_file( const std::string& target, const char* tag, bool sqlite ) : m_target( target ), m_sqlite( sqlite )
{
   const std::filesystem::path p( target );
   const std::filesystem::path dir = directory_of( target );
   std::string pattern = ( dir / ( "." + p.filename().string() + tag + "XXXXXX" ) ).string();
   m_fd = ::mkostemp( pattern.data(), O_CLOEXEC );
   if( m_fd < 0 ) {
      m_errno = errno;
      m_error = "cannot create a file in " + dir.string() + ": " + std::strerror( m_errno );
      return;
   }
   // mkstemp's 0600 would hide a CSV or a database from the group that reads the results.
   ::fchmod( m_fd, mode_t( mode_for( target ) ) );
   m_path = pattern;
}

atomic_file::~atomic_file()
{
   if( m_fd >= 0 ) {
      ::close( m_fd );
   }
   if( m_path.empty() ) {
      return;
   }
   ::unlink( m_path.c_str() );
   if( m_sqlite ) {
      for( const char* suffix : { "-journal", "-wal", "-shm" } ) {
         ::unlink( ( m_path + suffix ).c_str() );
      }
   }
}

bool atomic_file::write( std::string_view data )
{
   if( m_fd < 0 ) {
      return false;
   }
   while( !data.empty() ) {
      const ssize_t n = ::write( m_fd, data.data(), data.size() );
      if( n < 0 && errno == EINTR ) {
         continue;
      }
      if( n <= 0 ) {
         m_errno = n < 0 ? errno : ENOSPC;
         m_error = "cannot write " + m_target + ": " + std::strerror( m_errno );
         return false;
      }
      data.remove_prefix( std::size_t( n ) );
   }
   return true;
}

bool atomic_file::commit()
{
   if( m_fd < 0 ) {
      m_errno = m_errno != 0 ? m_errno : EBADF;
      return false;
   }
   // fsync covers what any descriptor of the file wrote (an ofstream, SQLite).
   const bool synced = ::fsync( m_fd ) == 0;
   const int sync_error = errno;
   const bool closed = ::close( m_fd ) == 0;
   const int close_error = errno;
   m_fd = -1;
   if( !synced || !closed ) {
      m_errno = !synced ? sync_error : close_error;
      m_error = "cannot write " + m_target + ": " + std::strerror( m_errno );
      return false;
   }
   if( std::rename( m_path.c_str(), m_target.c_str() ) != 0 ) {
      m_errno = errno;   // onto a directory: EISDIR
      m_error = "cannot create " + m_target + ": " + std::strerror( m_errno );
      return false;
   }
   m_path.clear();
   // The rename is durable once the directory is (tests/durability: without this a
   // power cut after the write had returned could bring the old file back).
   if( const int dfd = ::open( directory_of( m_target ).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC ); dfd >= 0 ) {
      ::fsync( dfd );
      ::close( dfd );
   }
   return true;
}

}  // namespace benchlog::detail
