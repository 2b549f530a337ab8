#include "output.hpp"

#include <atomic>
#include <csignal>
#include <ostream>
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

std::atomic< bool > stop_requested{ false };
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void request_stop( int signal_number )
{
   stop_requested.store( true );
   stop_signal = signal_number;
   // The next one does not wait for the work to stop.
   struct sigaction action {};
   action.sa_handler = remove_and_reraise;
   sigemptyset( &action.sa_mask );
   ::sigaction( signal_number, &action, nullptr );
}

void replace_handler( void ( *from )( int ), void ( *to )( int ) )
{
   for( const int signal_number : { SIGINT, SIGTERM, SIGHUP } ) {
      struct sigaction current {};
      if( ::sigaction( signal_number, nullptr, &current ) == 0 && current.sa_handler == from ) {
         struct sigaction action {};
         action.sa_handler = to;
         sigemptyset( &action.sa_mask );
         ::sigaction( signal_number, &action, nullptr );
      }
   }
}

}  // namespace

stop_on_interrupt::stop_on_interrupt()
{
   install_interrupt_handlers();
   replace_handler( remove_and_reraise, request_stop );
}

stop_on_interrupt::~stop_on_interrupt()
{
   replace_handler( request_stop, remove_and_reraise );
}

const std::atomic< bool >& stop_on_interrupt::flag() const noexcept
{
   return stop_requested;
}

int stop_on_interrupt::signal() const noexcept
{
   return int( stop_signal );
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
   m_atomic = std::make_unique< detail::atomic_file >( path );
   if( !m_atomic->ok() ) {
      m_ok = false;
      m_error = m_atomic->error();
      return;
   }
   m_guard = std::make_unique< removed_on_interrupt >( m_atomic->path() );
   m_file.open( m_atomic->path(), std::ios::binary | std::ios::trunc );
   if( !m_file ) {
      m_ok = false;
      m_error = "cannot write " + m_atomic->path();
      return;
   }
   m_out = &m_file;
}

atomic_output::~atomic_output()
{
   m_file.close();
   m_guard.reset();
   m_atomic.reset();   // removes the temporary file unless committed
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
   if( m_atomic == nullptr ) {
      return static_cast< bool >( *m_out ) || ( m_error = "cannot write to standard output", false );
   }
   m_file.close();
   if( !m_file ) {
      m_error = "cannot write " + m_path + " (disk full?)";
      return false;
   }
   if( !m_atomic->commit() ) {
      m_error = m_atomic->error();
      return false;
   }
   return true;
}

}  // namespace benchlog::cli
