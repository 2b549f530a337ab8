// The HTTP server in-process: the page and the API, uploads of logs merged into a
// database of the visitor's own, sessions, the size limit, idle removal.
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "benchlog/serve.hpp"
#include "serve_support.hpp"

namespace benchlog::serve::test {
namespace {

using json = nlohmann::json;

class running_server {
public:
   explicit running_server( const server_options& o ) : m_server( o, m_out, m_err ), m_thread( [ this ] { m_server.run(); } )
   {
      httplib::Client c( "127.0.0.1", m_server.port() );
      for( int i = 0; i < 100 && !c.Get( "/api/info" ); ++i ) {
         std::this_thread::sleep_for( std::chrono::milliseconds( 20 ) );
      }
   }
   ~running_server()
   {
      m_server.stop();
      m_thread.join();
   }
   httplib::Client client() { return httplib::Client( "127.0.0.1", m_server.port() ); }
   std::string output() const { return m_out.str() + m_err.str(); }

private:
   std::ostringstream m_out, m_err;
   server m_server;
   std::thread m_thread;
};

std::string read_file( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::stringstream s;
   s << in.rdbuf();
   return s.str();
}

server_options options_for( const fs::path& db )
{
   server_options o;
   o.database = db.string();
   o.port = 0;
   o.threads = 4;
   o.upload_limit = 256 * 1024;
   o.idle_timeout_s = 1;
   o.quiet = true;
   return o;
}

TEST( ServeHttp, PageInfoAndPlots )
{
   const auto db = named_db( "http.db", "maze", "geometric_RRT" );
   running_server s( options_for( db ) );
   auto c = s.client();
   const auto page = c.Get( "/" );
   ASSERT_TRUE( page );
   EXPECT_EQ( page->status, 200 );
   EXPECT_NE( page->get_header_value( "Content-Security-Policy" ).find( "default-src 'self'" ), std::string::npos );
   const auto info = c.Get( "/api/info" );
   ASSERT_TRUE( info );
   const auto j = json::parse( info->body );
   EXPECT_EQ( j[ "database" ][ "kind" ], "sqlite" );
   EXPECT_EQ( j[ "limits" ][ "upload_bytes" ], 256 * 1024 );
   EXPECT_EQ( j[ "versions" ], json( { "OMPL 1.5.2", "OMPL 1.10.0" } ) );
   EXPECT_EQ( j[ "problems" ][ 0 ][ "label" ], "maze" );
   const auto svg = c.Get( "/api/plot/cdf.svg?attribute=time" );
   ASSERT_TRUE( svg );
   EXPECT_EQ( svg->status, 200 );
   EXPECT_EQ( svg->get_header_value( "Content-Type" ), "image/svg+xml" );
   const auto bad = c.Get( "/api/plot/cdf.svg?attribute=nope" );
   ASSERT_TRUE( bad );
   EXPECT_EQ( bad->status, 400 );
   EXPECT_NE( json::parse( bad->body )[ "error" ].get< std::string >().find( "solution_length" ), std::string::npos );
   for( const char* path : { "/static/../../etc/passwd", "/static/%2e%2e%2fetc%2fpasswd", "/etc/passwd", "/api/plot/x" } ) {
      const auto r = c.Get( path );
      ASSERT_TRUE( r );
      EXPECT_EQ( r->status, 404 ) << path;
      EXPECT_EQ( r->body.find( "root:" ), std::string::npos );
   }
   EXPECT_EQ( s.output(), "" ) << "nothing logged per request by default";
}

TEST( ServeHttp, UploadOfLogsIsMergedForThatVisitorOnly )
{
   const auto db = named_db( "upload.db", "maze", "geometric_RRT" );
   running_server s( options_for( db ) );
   auto c = s.client();
   const auto dir = benchlog::test::fixtures_dir() / "valid";
   httplib::MultipartFormDataItems items = {
      { "files", read_file( dir / "ompl-0.9.0.log" ), "a.log", "text/plain" },
      { "files", read_file( dir / "edge-crlf.log" ), "b.log", "text/plain" },
   };
   const auto r = c.Post( "/api/upload", items );
   ASSERT_TRUE( r );
   ASSERT_EQ( r->status, 200 ) << r->body;
   const auto j = json::parse( r->body );
   const std::string token = j[ "db" ];
   EXPECT_EQ( token.size(), 32u );
   const std::string cookie = r->get_header_value( "Set-Cookie" ).substr( 0, r->get_header_value( "Set-Cookie" ).find( ';' ) );
   EXPECT_EQ( cookie.size(), std::string( "benchlog_session=" ).size() + 32 );
   EXPECT_NE( r->get_header_value( "Set-Cookie" ).find( "HttpOnly" ), std::string::npos );
   const auto mine = c.Get( ( "/api/info?db=" + token ).c_str(), { { "Cookie", cookie } } );
   ASSERT_TRUE( mine );
   ASSERT_EQ( mine->status, 200 ) << mine->body;
   const auto info = json::parse( mine->body );
   EXPECT_EQ( info[ "database" ][ "upload" ], true );
   EXPECT_EQ( info[ "experiments" ].size(), 2u );
   const auto plot = c.Get( ( "/api/plot/performance.svg?db=" + token ).c_str(), { { "Cookie", cookie } } );
   ASSERT_TRUE( plot );
   EXPECT_EQ( plot->status, 200 ) << plot->body;
   // Another visitor (no cookie, or another session) does not see it.
   const auto other = c.Get( ( "/api/info?db=" + token ).c_str() );
   ASSERT_TRUE( other );
   EXPECT_EQ( other->status, 404 );
   const auto forged = c.Get( ( "/api/info?db=" + token ).c_str(), { { "Cookie", "benchlog_session=0123456789abcdef0123456789abcdef" } } );
   ASSERT_TRUE( forged );
   EXPECT_EQ( forged->status, 404 );
   // Removed after the idle time (1 s here).
   std::this_thread::sleep_for( std::chrono::milliseconds( 3500 ) );
   const auto gone = c.Get( ( "/api/info?db=" + token ).c_str(), { { "Cookie", cookie } } );
   ASSERT_TRUE( gone );
   EXPECT_EQ( gone->status, 404 );
}

TEST( ServeHttp, UploadLimitsAndBadUploads )
{
   const auto db = named_db( "limits.db", "maze", "geometric_RRT" );
   running_server s( options_for( db ) );
   auto c = s.client();
   const auto big = c.Post( "/api/upload", httplib::MultipartFormDataItems{ { "files", std::string( 300 * 1024, 'x' ), "big.log", "text/plain" } } );
   ASSERT_TRUE( big );
   EXPECT_EQ( big->status, 413 );
   EXPECT_NE( json::parse( big->body )[ "error" ].get< std::string >().find( "256" ), std::string::npos ) << big->body;
   const auto text = c.Post( "/api/upload", httplib::MultipartFormDataItems{ { "files", "not a database", "x.db", "application/octet-stream" } } );
   ASSERT_TRUE( text );
   EXPECT_EQ( text->status, 400 );
   EXPECT_NE( json::parse( text->body )[ "error" ].get< std::string >().find( "cannot be used" ), std::string::npos ) << text->body;
   const auto exe = c.Post( "/api/upload", httplib::MultipartFormDataItems{ { "files", "x", "../../evil.sh", "text/plain" } } );
   ASSERT_TRUE( exe );
   EXPECT_EQ( exe->status, 400 );
   const auto bad_log = c.Post( "/api/upload", httplib::MultipartFormDataItems{ { "files", "this is no log\n", "x.log", "text/plain" } } );
   ASSERT_TRUE( bad_log );
   EXPECT_EQ( bad_log->status, 400 );
   EXPECT_NE( json::parse( bad_log->body )[ "error" ].get< std::string >().find( "x.log" ), std::string::npos ) << bad_log->body;
   // An uploaded database is opened read-only and checked.
   const auto hostile = named_db( "hostile-upload.db", "<b>maze</b>", "geometric_RRT" );
   const auto ok = c.Post( "/api/upload", httplib::MultipartFormDataItems{ { "files", read_file( hostile ), "h.db", "application/octet-stream" } } );
   ASSERT_TRUE( ok );
   EXPECT_EQ( ok->status, 200 ) << ok->body;
}

}  // namespace
}  // namespace benchlog::serve::test
