// A PostgreSQL target whose server never answers, stalls after the start-up, or
// sends garbage: every command ends with exit code 3 and a message that names the
// host and the timeout, within a bounded time (spec/database.md, "Timeouts").
// No PostgreSQL server needed: the servers are sockets of this process.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <thread>

#include "pg_support.hpp"

namespace {

using namespace benchlog::test;
using namespace benchlog::test::pg;
using benchlog::test::pg::spawn;   // benchlog ARGS..., not any program (process.hpp)

enum class behaviour {
   silent,    // accepts the connection, reads, never writes
   stall,     // completes the start-up, answers the first query (the session settings), then reads forever
   garbage,   // answers anything with bytes that are not the protocol, then closes
};

class fake_server {
public:
   explicit fake_server( behaviour b ) : m_behaviour( b )
   {
      m_listen = ::socket( AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0 );
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_addr.s_addr = htonl( INADDR_LOOPBACK );
      socklen_t n = sizeof a;
      if( ::bind( m_listen, reinterpret_cast< sockaddr* >( &a ), n ) != 0 || ::listen( m_listen, 16 ) != 0 || ::getsockname( m_listen, reinterpret_cast< sockaddr* >( &a ), &n ) != 0 ) {
         ADD_FAILURE() << "cannot listen: " << std::strerror( errno );
      }
      m_port = ntohs( a.sin_port );
      m_accepter = std::thread( [ this ] { accept_loop(); } );
   }

   ~fake_server()
   {
      m_stop = true;
      ::shutdown( m_listen, SHUT_RDWR );
      m_accepter.join();
      {
         std::lock_guard< std::mutex > lock( m_mutex );
         for( int fd : m_clients ) {
            ::shutdown( fd, SHUT_RDWR );
         }
      }
      for( auto& t : m_handlers ) {
         t.join();
      }
      for( int fd : m_clients ) {
         ::close( fd );
      }
      ::close( m_listen );
   }

   std::string uri() const { return "postgresql://benchlog@127.0.0.1:" + std::to_string( m_port ) + "/bench"; }
   int connections() const { return m_connections; }

private:
   void accept_loop()
   {
      while( !m_stop ) {
         const int fd = ::accept4( m_listen, nullptr, nullptr, SOCK_CLOEXEC );
         if( fd < 0 ) {
            return;
         }
         ++m_connections;
         std::lock_guard< std::mutex > lock( m_mutex );
         m_clients.push_back( fd );
         m_handlers.emplace_back( [ this, fd ] { serve( fd ); } );
      }
   }

   static bool read_exactly( int fd, char* p, std::size_t n )
   {
      while( n > 0 ) {
         const ssize_t r = ::read( fd, p, n );
         if( r <= 0 ) {
            return false;
         }
         p += r;
         n -= std::size_t( r );
      }
      return true;
   }

   static std::uint32_t be32( const char* p )
   {
      std::uint32_t v;
      std::memcpy( &v, p, 4 );
      return ntohl( v );
   }

   static void message( std::string& out, char type, const std::string& body )
   {
      out += type;
      const std::uint32_t n = htonl( std::uint32_t( body.size() + 4 ) );
      out.append( reinterpret_cast< const char* >( &n ), 4 );
      out += body;
   }

   static void send_all( int fd, const std::string& s ) { static_cast< void >( ::send( fd, s.data(), s.size(), MSG_NOSIGNAL ) ); }

   void serve( int fd )
   {
      char buffer[ 4096 ];
      if( m_behaviour == behaviour::silent ) {
         while( ::read( fd, buffer, sizeof buffer ) > 0 ) {
         }
         return;
      }
      if( m_behaviour == behaviour::garbage ) {
         if( ::read( fd, buffer, sizeof buffer ) > 0 ) {
            send_all( fd, "HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n" );
         }
         return;
      }
      // Start-up: an SSL or GSS request first is refused ('N'), then the start-up packet.
      for( ;; ) {
         char head[ 8 ];
         if( !read_exactly( fd, head, 8 ) ) {
            return;
         }
         const std::uint32_t length = be32( head );
         const std::uint32_t code = be32( head + 4 );
         if( length < 8 || length > sizeof buffer || !read_exactly( fd, buffer, length - 8 ) ) {
            return;
         }
         if( code == 80877103 || code == 80877104 ) {
            send_all( fd, "N" );
            continue;
         }
         break;
      }
      std::string reply;
      message( reply, 'R', std::string( "\0\0\0\0", 4 ) );   // AuthenticationOk
      for( const char* kv : { "server_encoding\0UTF8", "client_encoding\0UTF8", "server_version\0" "15.0", "standard_conforming_strings\0on" } ) {
         message( reply, 'S', std::string( kv, std::strlen( kv ) + 1 + std::strlen( kv + std::strlen( kv ) + 1 ) ) + '\0' );
      }
      message( reply, 'K', std::string( 8, '\1' ) );
      message( reply, 'Z', "I" );
      send_all( fd, reply );
      // The first query (the session settings): "SET" and ready; then nothing more.
      char head[ 5 ];
      if( !read_exactly( fd, head, 5 ) ) {
         return;
      }
      const std::uint32_t length = be32( head + 1 );
      std::string body( length - 4, '\0' );
      if( !read_exactly( fd, body.data(), body.size() ) ) {
         return;
      }
      std::string answer;
      message( answer, 'C', std::string( "SET", 4 ) );
      message( answer, 'Z', "I" );
      send_all( fd, answer );
      while( ::read( fd, buffer, sizeof buffer ) > 0 ) {
      }
   }

   behaviour m_behaviour;
   int m_listen = -1;
   int m_port = 0;
   std::atomic< bool > m_stop{ false };
   std::atomic< int > m_connections{ 0 };
   std::mutex m_mutex;
   std::vector< int > m_clients;
   std::vector< std::thread > m_handlers;
   std::thread m_accepter;
};

struct timed {
   process_result result;
   double seconds = 0;
};

// Runs every command at once (the limits are the same for each); each outcome and
// the time all of them took.
std::vector< process_result > run_all( const std::vector< std::vector< std::string > >& commands, const std::vector< std::string >& env, double& seconds )
{
   const auto start = std::chrono::steady_clock::now();
   const temp_dir dir( "benchlog-pgtest-outputs" );
   std::vector< pid_t > pids;
   for( std::size_t i = 0; i < commands.size(); ++i ) {
      pids.push_back( spawn( commands[ i ], dir / ( "out" + std::to_string( i ) ), dir / ( "err" + std::to_string( i ) ), env ) );
   }
   std::vector< process_result > out( commands.size() );
   for( std::size_t i = 0; i < commands.size(); ++i ) {
      out[ i ].status = wait_for( pids[ i ] );
      out[ i ].out = read_file( dir / ( "out" + std::to_string( i ) ) );
      out[ i ].err = read_file( dir / ( "err" + std::to_string( i ) ) );
   }
   seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
   return out;
}

timed run_timed( const std::vector< std::string >& args, const std::vector< std::string >& env )
{
   timed t;
   t.result = run_all( { args }, env, t.seconds ).front();
   return t;
}

// Every command that takes a PostgreSQL target, run at once against `server`: each
// ends with exit code 3 and a message with every one of `expected`, all within `limit`
// seconds, and leaves no output file.
void expect_every_command_fails( const fake_server& server, const std::string& name, double limit, const std::vector< std::string >& expected )
{
   const temp_dir dir( "benchlog-pgtest-" + name );
   const auto log = ( fixtures_dir() / "valid" / "ompl-1.0.log" ).string();
   const std::string uri = server.uri();
   const std::vector< std::vector< std::string > > all = { { "merge", "-d", uri, log },
                                                          { "info", uri },
                                                          { "export", uri, "--to", "sqlite", "-o", ( dir / "x.db" ).string() },
                                                          { "migrate", uri },
                                                          { "compare", uri, log },
                                                          { "report", uri, "-o", ( dir / "r.html" ).string() },
                                                          { "serve", uri, "--port", "0" } };
   // Short limits, and nothing of the machine's PG* settings.
   const std::vector< std::string > env = { "PGCONNECT_TIMEOUT=2", "BENCHLOG_PG_TIMEOUT=1", "PGSSLMODE=disable", "PGGSSENCMODE=disable", "PGPASSWORD=x" };
   double seconds = 0;
   const auto outcomes = run_all( all, env, seconds );
   EXPECT_LT( seconds, limit );
   for( std::size_t i = 0; i < all.size(); ++i ) {
      EXPECT_EQ( outcomes[ i ].status, 3 ) << all[ i ][ 0 ] << ": " << outcomes[ i ].err;
      for( const auto& e : expected ) {
         EXPECT_NE( outcomes[ i ].err.find( e ), std::string::npos ) << all[ i ][ 0 ] << ": " << outcomes[ i ].err;
      }
   }
   EXPECT_FALSE( fs::exists( dir / "x.db" ) );
   EXPECT_FALSE( fs::exists( dir / "r.html" ) );
}

}  // namespace

// Accepts and never answers: libpq's connect_timeout ends the wait.
TEST( PostgresUnresponsive, ServerThatNeverAnswers )
{
   fake_server server( behaviour::silent );
   expect_every_command_fails( server, "silent", 12, { "127.0.0.1", "timeout expired (connect_timeout 2 s" } );
}

// Without PGCONNECT_TIMEOUT the default (10 s) applies, and a URI's connect_timeout wins over it.
TEST( PostgresUnresponsive, UriConnectTimeoutOverridesTheDefault )
{
   fake_server server( behaviour::silent );
   const timed t = run_timed( { "info", server.uri() + "?connect_timeout=2" }, { "PGSSLMODE=disable", "PGGSSENCMODE=disable" } );
   EXPECT_EQ( t.result.status, 3 ) << t.result.err;
   EXPECT_LT( t.seconds, 8 );
   EXPECT_NE( t.result.err.find( "(connect_timeout 2 s" ), std::string::npos ) << t.result.err;
}

// Completes the start-up and the session settings, then never answers: the client's
// own deadline (BENCHLOG_PG_TIMEOUT) ends the wait.
TEST( PostgresUnresponsive, ServerThatStallsAfterTheStartup )
{
   fake_server server( behaviour::stall );
   expect_every_command_fails( server, "stall", 10, { "no answer from the server at 127.0.0.1:", "for 1 s (BENCHLOG_PG_TIMEOUT" } );
   EXPECT_GT( server.connections(), 0 );
}

// Bytes that are not the protocol: libpq's error at once.
TEST( PostgresUnresponsive, ServerThatSendsGarbage )
{
   fake_server server( behaviour::garbage );
   expect_every_command_fails( server, "garbage", 6, { "cannot connect to postgresql://benchlog@127.0.0.1:" } );
}
