#include "output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <ostream>
#include <unistd.h>

namespace benchlog::cli {

atomic_output::atomic_output( const std::string& path, std::ostream& standard_output ) : m_path( path ), m_out( &standard_output )
{
   if( path == "-" ) {
      return;
   }
   const std::filesystem::path target( path );
   const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path( "." );
   std::string pattern = ( dir / ( "." + target.filename().string() + ".tmp-XXXXXX" ) ).string();
   const int fd = ::mkstemp( pattern.data() );
   if( fd < 0 ) {
      m_ok = false;
      m_error = "cannot create a file in " + dir.string() + ": " + std::strerror( errno );
      return;
   }
   ::close( fd );
   m_temp = pattern;
   m_file.open( m_temp, std::ios::binary | std::ios::trunc );
   if( !m_file ) {
      m_ok = false;
      m_error = "cannot write " + m_temp;
      return;
   }
   m_out = &m_file;
}

atomic_output::~atomic_output()
{
   if( !m_temp.empty() && !m_committed ) {
      m_file.close();
      std::remove( m_temp.c_str() );
   }
}

std::ostream& atomic_output::stream() noexcept
{
   return *m_out;
}

bool atomic_output::commit()
{
   if( !m_ok ) {
      return false;
   }
   m_out->flush();
   if( m_temp.empty() ) {
      return static_cast< bool >( *m_out ) || ( m_error = "cannot write to standard output", false );
   }
   m_file.close();
   if( !m_file ) {
      m_error = "cannot write " + m_path + " (disk full?)";
      return false;
   }
   // Durable before visible: the rename must not expose an unwritten file.
   if( const int fd = ::open( m_temp.c_str(), O_RDONLY ); fd >= 0 ) {
      ::fsync( fd );
      ::close( fd );
   }
   if( std::rename( m_temp.c_str(), m_path.c_str() ) != 0 ) {
      m_error = "cannot create " + m_path + ": " + std::strerror( errno );
      return false;
   }
   m_committed = true;
   return true;
}

}  // namespace benchlog::cli
