#include "output.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <ostream>
#include <sys/stat.h>
#include <unistd.h>

namespace benchlog::cli {

namespace {

// The paths to remove on a signal: written before a slot is published, read by the
// handler, so only atomics and unlink() (async-signal-safe) are used there.
constexpr int max_interrupt_paths = 32;
std::atomic< const char* > interrupt_paths[ max_interrupt_paths ];

extern "C" void remove_and_reraise( int signal_number )
{
   for( auto& slot : interrupt_paths ) {
      if( const char* path = slot.exchange( nullptr ) ) {
         ::unlink( path );
      }
   }
   std::signal( signal_number, SIG_DFL );
   std::raise( signal_number );
}

void install_interrupt_handlers()
{
   static const bool installed = [] {
      struct sigaction action {};
      action.sa_handler = remove_and_reraise;
      sigemptyset( &action.sa_mask );
      for( const int signal_number : { SIGINT, SIGTERM, SIGHUP } ) {
         struct sigaction previous {};
         // A signal the caller ignores (nohup) stays ignored.
         if( ::sigaction( signal_number, nullptr, &previous ) == 0 && previous.sa_handler != SIG_IGN ) {
            ::sigaction( signal_number, &action, nullptr );
         }
      }
      return true;
   }();
   (void)installed;
}

}  // namespace

// mkstemp's 0600 would hide a CSV or a database from the group that reads the results.
unsigned mode_for( const std::string& target )
{
   struct stat st {};
   if( ::stat( target.c_str(), &st ) == 0 && S_ISREG( st.st_mode ) ) {
      return st.st_mode & 07777;
   }
   const mode_t mask = ::umask( 0 );
   ::umask( mask );
   return 0666 & ~mask;
}

removed_on_interrupt::removed_on_interrupt( const std::string& path, bool sqlite )
{
   install_interrupt_handlers();
   const char* suffixes[ 4 ] = { "", "-journal", "-wal", "-shm" };
   for( int k = 0; k < ( sqlite ? 4 : 1 ); ++k ) {
      m_paths[ k ] = path + suffixes[ k ];
      for( int i = 0; i < max_interrupt_paths; ++i ) {
         const char* expected = nullptr;
         if( interrupt_paths[ i ].compare_exchange_strong( expected, m_paths[ k ].c_str() ) ) {
            m_slots[ k ] = i;
            break;
         }
      }
   }
}

removed_on_interrupt::~removed_on_interrupt()
{
   for( int k = 0; k < 4; ++k ) {
      if( m_slots[ k ] >= 0 ) {
         const char* mine = m_paths[ k ].c_str();
         interrupt_paths[ m_slots[ k ] ].compare_exchange_strong( mine, nullptr );
      }
   }
}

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
   ::fchmod( fd, mode_for( path ) );
   ::close( fd );
   m_temp = pattern;
   m_guard = std::make_unique< removed_on_interrupt >( m_temp );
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
      const bool synced = ::fsync( fd ) == 0;
      const int error = errno;
      ::close( fd );
      if( !synced ) {
         m_error = "cannot write " + m_path + ": " + std::strerror( error );
         return false;
      }
   }
   if( std::rename( m_temp.c_str(), m_path.c_str() ) != 0 ) {
      m_error = "cannot create " + m_path + ": " + std::strerror( errno );
      return false;
   }
   m_committed = true;
   // The rename is durable once the directory is (tests/durability: without this a
   // power cut after the command had finished could bring the old file back).
   const std::filesystem::path target( m_path );
   const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path( "." );
   if( const int fd = ::open( dir.c_str(), O_RDONLY | O_DIRECTORY ); fd >= 0 ) {
      ::fsync( fd );
      ::close( fd );
   }
   return true;
}

}  // namespace benchlog::cli
