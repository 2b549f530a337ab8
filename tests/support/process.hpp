// The one process runner of the test suites: a program with its arguments (no shell),
// standard input from a file, standard output and error captured, an optional timeout
// and environment. run_shell() and shell_quote() for the few tests that need a shell.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace benchlog::test {

struct process_options {
   // Implicit: a file for standard input is the most common option.
   process_options( std::filesystem::path in = "/dev/null" ) : input( std::move( in ) ) {}   // NOLINT(google-explicit-constructor)

   std::filesystem::path input;                 // standard input
   std::vector< std::string > env;              // NAME=value, added or replacing the inherited one
   std::vector< std::string > drop_env;         // inherited variables whose name starts so are dropped
   std::filesystem::path directory;             // the working directory; empty: ours
   double timeout_seconds = 0;                  // > 0: killed (with its process group) after this
   bool merge_stderr = false;                   // standard error into out, interleaved as written
};

struct process_result {
   int status = -1;   // exit code; 128 + signal when killed; -1 when it could not start
   int signal = 0;    // the signal that ended it, 0 if it exited
   bool timed_out = false;
   std::string out;
   std::string err;
   bool exited( int code ) const { return signal == 0 && status == code; }
};

inline std::string shell_quote( const std::string& s )
{
   std::string out = "'";
   for( const char c : s ) {
      out += c == '\'' ? std::string( "'\\''" ) : std::string( 1, c );
   }
   return out + "'";
}

namespace detail {

// The environment of a child: ours, minus drop_env and the names env sets, plus env.
inline std::vector< std::string > child_environment( const process_options& o )
{
   std::vector< std::string > out = o.env;
   for( char** e = environ; *e != nullptr; ++e ) {
      const std::string var = *e;
      bool keep = true;
      for( const auto& prefix : o.drop_env ) {
         keep = keep && var.rfind( prefix, 0 ) != 0;
      }
      for( const auto& set : o.env ) {
         keep = keep && var.rfind( set.substr( 0, set.find( '=' ) + 1 ), 0 ) != 0;
      }
      if( keep ) {
         out.push_back( var );
      }
   }
   return out;
}

inline std::vector< char* > pointers( std::vector< std::string >& strings )
{
   std::vector< char* > out;
   for( auto& s : strings ) {
      out.push_back( s.data() );
   }
   out.push_back( nullptr );
   return out;
}

// posix_spawnp with the file actions already set; -1 when it cannot start.
inline pid_t start( std::vector< std::string > argv, const process_options& o, posix_spawn_file_actions_t& actions, bool own_group )
{
   std::vector< std::string > env = child_environment( o );
   const auto args = pointers( argv );
   const auto envp = pointers( env );
   if( !o.directory.empty() ) {
      posix_spawn_file_actions_addchdir_np( &actions, o.directory.c_str() );
   }
   // The signals a test sends at their defaults, none blocked (a test runner may ignore
   // SIGINT, and a child inherits that).
   posix_spawnattr_t attributes;
   posix_spawnattr_init( &attributes );
   sigset_t defaults;
   sigemptyset( &defaults );
   for( const int s : { SIGINT, SIGTERM, SIGHUP, SIGPIPE } ) {
      sigaddset( &defaults, s );
   }
   sigset_t none;
   sigemptyset( &none );
   posix_spawnattr_setsigdefault( &attributes, &defaults );
   posix_spawnattr_setsigmask( &attributes, &none );
   short flags = POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK;
   if( own_group ) {
      flags |= POSIX_SPAWN_SETPGROUP;
      posix_spawnattr_setpgroup( &attributes, 0 );
   }
   posix_spawnattr_setflags( &attributes, flags );
   pid_t pid = -1;
   if( argv.empty() || posix_spawnp( &pid, args[ 0 ], &actions, &attributes, args.data(), envp.data() ) != 0 ) {
      pid = -1;
   }
   posix_spawnattr_destroy( &attributes );
   posix_spawn_file_actions_destroy( &actions );
   return pid;
}

inline void decode( int status, process_result& r )
{
   if( WIFEXITED( status ) ) {
      r.status = WEXITSTATUS( status );
   }
   else if( WIFSIGNALED( status ) ) {
      r.signal = WTERMSIG( status );
      r.status = 128 + r.signal;
   }
}

}  // namespace detail

// Starts argv (a path, or a name looked up in PATH) with its output in files and
// returns once it runs, for tests that race or signal processes; -1 when it cannot
// start. posix_spawn returns after the child's exec: a FIFO as input needs a writer first.
inline pid_t spawn( const std::vector< std::string >& argv, const std::filesystem::path& out, const std::filesystem::path& err, const process_options& o = {} )
{
   posix_spawn_file_actions_t actions;
   posix_spawn_file_actions_init( &actions );
   posix_spawn_file_actions_addopen( &actions, STDIN_FILENO, o.input.c_str(), O_RDONLY, 0 );
   posix_spawn_file_actions_addopen( &actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644 );
   if( o.merge_stderr || err.empty() ) {
      posix_spawn_file_actions_adddup2( &actions, STDOUT_FILENO, STDERR_FILENO );
   }
   else {
      posix_spawn_file_actions_addopen( &actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644 );
   }
   return detail::start( argv, o, actions, false );
}

// Waits for a spawned process: its exit code, 128 + signal when killed, -1 for no
// process; its peak resident memory in KiB when asked.
inline int wait_for( pid_t pid, long* max_rss_kib = nullptr )
{
   if( pid < 0 ) {
      return -1;
   }
   int status = 0;
   struct rusage usage {};
   while( ::wait4( pid, &status, 0, &usage ) < 0 ) {
      if( errno != EINTR ) {
         return -1;
      }
   }
   if( max_rss_kib != nullptr ) {
      *max_rss_kib = usage.ru_maxrss;
   }
   process_result r;
   detail::decode( status, r );
   return r.status;
}

// Runs argv to its end and captures what it printed.
inline process_result run( const std::vector< std::string >& argv, const process_options& o = {} )
{
   process_result r;
   int out[ 2 ];
   int err[ 2 ];
   if( ::pipe2( out, O_CLOEXEC ) != 0 ) {
      return r;
   }
   if( ::pipe2( err, O_CLOEXEC ) != 0 ) {
      ::close( out[ 0 ] );
      ::close( out[ 1 ] );
      return r;
   }
   posix_spawn_file_actions_t actions;
   posix_spawn_file_actions_init( &actions );
   posix_spawn_file_actions_addopen( &actions, STDIN_FILENO, o.input.c_str(), O_RDONLY, 0 );
   posix_spawn_file_actions_adddup2( &actions, out[ 1 ], STDOUT_FILENO );
   posix_spawn_file_actions_adddup2( &actions, o.merge_stderr ? out[ 1 ] : err[ 1 ], STDERR_FILENO );
   const bool timed = o.timeout_seconds > 0;
   const pid_t pid = detail::start( argv, o, actions, timed );
   ::close( out[ 1 ] );
   ::close( err[ 1 ] );
   const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration< double >( o.timeout_seconds );
   struct pollfd fds[ 2 ] = { { out[ 0 ], POLLIN, 0 }, { err[ 0 ], POLLIN, 0 } };
   std::string* texts[ 2 ] = { &r.out, &r.err };
   // Read both until they close (a grandchild may hold them: the timeout kills the group).
   while( pid > 0 && ( fds[ 0 ].fd >= 0 || fds[ 1 ].fd >= 0 ) ) {
      int wait_ms = -1;
      if( timed && !r.timed_out ) {
         const auto left = std::chrono::duration_cast< std::chrono::milliseconds >( deadline - std::chrono::steady_clock::now() ).count();
         if( left <= 0 ) {
            ::kill( -pid, SIGKILL );
            r.timed_out = true;
         }
         wait_ms = left <= 0 ? -1 : static_cast< int >( left );
      }
      if( ::poll( fds, 2, wait_ms ) < 0 && errno != EINTR ) {
         break;
      }
      for( int i = 0; i < 2; ++i ) {
         if( fds[ i ].fd >= 0 && ( fds[ i ].revents & ( POLLIN | POLLHUP | POLLERR ) ) != 0 ) {
            char buffer[ 65536 ];
            const ssize_t n = ::read( fds[ i ].fd, buffer, sizeof( buffer ) );
            if( n > 0 ) {
               texts[ i ]->append( buffer, static_cast< std::size_t >( n ) );
            }
            else if( n == 0 || errno != EINTR ) {
               ::close( fds[ i ].fd );
               fds[ i ].fd = -1;
            }
         }
      }
   }
   for( const auto& f : fds ) {
      if( f.fd >= 0 ) {
         ::close( f.fd );
      }
   }
   if( pid < 0 ) {
      return r;
   }
   int status = 0;
   while( ::waitpid( pid, &status, 0 ) < 0 && errno == EINTR ) {
   }
   detail::decode( status, r );
   return r;
}

// `command` run by /bin/sh -c (pipes, redirections, umask), for the tests that need them.
inline process_result run_shell( const std::string& command, const process_options& o = {} )
{
   return run( { "/bin/sh", "-c", command }, o );
}

}  // namespace benchlog::test
