// The connection, errors and the small helpers of detail.hpp.
#include <poll.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include "benchlog/value.hpp"
#include "detail.hpp"

namespace benchlog::postgres {

namespace {

bool starts_with( std::string_view s, std::string_view prefix ) noexcept
{
   return s.substr( 0, prefix.size() ) == prefix;
}

std::string trimmed( const char* message )
{
   std::string m = message != nullptr ? message : "";
   while( !m.empty() && ( m.back() == '\n' || m.back() == ' ' ) ) {
      m.pop_back();
   }
   // libpq's multi-line messages read better on one line.
   for( auto& c : m ) {
      if( c == '\n' ) {
         c = ' ';
      }
   }
   return m;
}

// user@host:port/dbname from whatever libpq was given, without the password.
std::string display_of( const std::string& info, PGconn* c )
{
   std::string user;
   std::string host;
   std::string port;
   std::string dbname;
   if( c != nullptr && PQstatus( c ) == CONNECTION_OK ) {
      user = PQuser( c );
      host = PQhost( c );
      port = PQport( c );
      dbname = PQdb( c );
   }
   else {
      char* why = nullptr;
      PQconninfoOption* options = PQconninfoParse( info.c_str(), &why );
      PQfreemem( why );
      for( auto* o = options; o != nullptr && o->keyword != nullptr; ++o ) {
         const std::string value = o->val != nullptr ? o->val : "";
         const std::string key = o->keyword;
         if( key == "user" ) {
            user = value;
         }
         else if( key == "host" ) {
            host = value;
         }
         else if( key == "port" ) {
            port = value;
         }
         else if( key == "dbname" ) {
            dbname = value;
         }
      }
      PQconninfoFree( options );
      const auto env = []( const char* name ) {
         const char* v = std::getenv( name );
         return std::string( v != nullptr ? v : "" );
      };
      user = user.empty() ? env( "PGUSER" ) : user;
      host = host.empty() ? env( "PGHOST" ) : host;
      port = port.empty() ? env( "PGPORT" ) : port;
      dbname = dbname.empty() ? env( "PGDATABASE" ) : dbname;
   }
   std::string out = "postgresql://";
   if( !user.empty() ) {
      out += user + "@";
   }
   out += host.empty() ? "localhost" : host;
   if( !port.empty() ) {
      out += ":" + port;
   }
   return out + "/" + dbname;
}

void ignore_notice( void*, const char* ) {}

// The value libpq uses for a connection setting ("" when none).
std::string setting_of( PGconn* c, const char* keyword )
{
   std::string out;
   PQconninfoOption* options = c != nullptr ? PQconninfo( c ) : nullptr;
   for( auto* o = options; o != nullptr && o->keyword != nullptr; ++o ) {
      if( std::strcmp( o->keyword, keyword ) == 0 && o->val != nullptr ) {
         out = o->val;
      }
   }
   PQconninfoFree( options );
   return out;
}

}  // namespace

error::error( const std::string& message, bool fatal, std::string sqlstate ) : storage::database_error( message, fatal ), m_sqlstate( std::move( sqlstate ) ) {}

bool is_target( std::string_view database ) noexcept
{
   return starts_with( database, "postgresql://" ) || starts_with( database, "postgres://" ) || starts_with( database, "pg:" );
}

std::string conninfo( std::string_view database )
{
   if( starts_with( database, "pg:" ) ) {
      return std::string( database.substr( 3 ) );
   }
   return std::string( database );
}

connection::connection( const std::string& database ) : m_conninfo( conninfo( database ) )
{
   // Defaults before dbname: the URI's or key=value settings (expand_dbname) and
   // PGCONNECT_TIMEOUT take their place (spec/database.md, "Timeouts").
   std::vector< const char* > keys;
   std::vector< const char* > values;
   if( std::getenv( "PGCONNECT_TIMEOUT" ) == nullptr ) {
      keys.push_back( "connect_timeout" );
      values.push_back( "10" );
   }
   // A host that vanished (network, power): found by the kernel, not by waiting.
   for( const auto& [ key, value ] : { std::pair{ "keepalives_idle", "60" }, std::pair{ "keepalives_interval", "10" }, std::pair{ "keepalives_count", "6" }, std::pair{ "tcp_user_timeout", "120000" } } ) {
      keys.push_back( key );
      values.push_back( value );
   }
   keys.push_back( "dbname" );
   values.push_back( m_conninfo.c_str() );
   keys.push_back( nullptr );
   values.push_back( nullptr );
   m_conn = PQconnectdbParams( keys.data(), values.data(), 1 );
   if( m_conn == nullptr || PQstatus( m_conn ) != CONNECTION_OK ) {
      std::string why = m_conn != nullptr ? trimmed( PQerrorMessage( m_conn ) ) : "out of memory";
      if( why.find( "timeout expired" ) != std::string::npos ) {
         why += " (connect_timeout " + setting_of( m_conn, "connect_timeout" ) + " s: PGCONNECT_TIMEOUT or the URI's connect_timeout sets it)";
      }
      const std::string where = display_of( m_conninfo, nullptr );
      PQfinish( m_conn );
      m_conn = nullptr;
      throw error( "cannot connect to " + where + ": " + why, true );
   }
   configure();
}

connection::~connection()
{
   PQfinish( m_conn );
}

void connection::configure()
{
   PQsetNoticeProcessor( m_conn, &ignore_notice, nullptr );
   // Non-blocking: every wait for the server is a poll with a deadline (detail::wait).
   if( PQsetnonblocking( m_conn, 1 ) != 0 ) {
      throw error( "cannot make the connection non-blocking: " + trimmed( PQerrorMessage( m_conn ) ), true );
   }
   // Bytes of a log go to the server unchanged; the server still checks them
   // against its encoding (a UTF8 database refuses invalid UTF-8: SQL_ASCII keeps all).
   // (A SET, not PQsetClientEncoding, which waits without a deadline.)
   const char* server = PQparameterStatus( m_conn, "server_encoding" );
   const std::string encoding = server != nullptr ? "SET client_encoding = " + detail::literal( m_conn, server ) + "; " : std::string();
   // Shortest exact text for doubles (PostgreSQL 12 and later), no notices, and
   // nothing of the session's search_path games: the tables are the first schema's.
   // A lock waited for longer than 120 s ends the statement (as SQLite's busy
   // timeout), unless the session has its own lock_timeout (PGOPTIONS, ALTER ROLE).
   execute( encoding + "SET extra_float_digits = 1; SET client_min_messages = warning; SET standard_conforming_strings = on; "
            "SELECT set_config('lock_timeout', '120s', false) FROM pg_settings WHERE name = 'lock_timeout' AND source = 'default'" );
   m_display = display_of( m_conninfo, m_conn );
}

void connection::execute( const std::string& sql )
{
   detail::exec( m_conn, sql, PGRES_COMMAND_OK, PGRES_TUPLES_OK );
}

bool connection::broken() const noexcept
{
   return m_conn == nullptr || PQstatus( m_conn ) != CONNECTION_OK;
}

bool connection::reconnect()
{
   PQreset( m_conn );
   if( PQstatus( m_conn ) != CONNECTION_OK ) {
      return false;
   }
   configure();
   return true;
}

namespace detail {

std::int64_t result::integer( int row, int column ) const
{
   const auto t = text( row, column );
   std::int64_t v = 0;
   std::from_chars( t.data(), t.data() + t.size(), v );
   return v;
}

std::int64_t result::affected() const noexcept
{
   const char* n = m_r == nullptr ? "" : PQcmdTuples( m_r );
   std::int64_t v = 0;
   std::from_chars( n, n + std::strlen( n ), v );
   return v;
}

bool data_error( std::string_view s ) noexcept
{
   return starts_with( s, "22" ) || starts_with( s, "23" ) || starts_with( s, "42" ) || starts_with( s, "54" );
}

bool retryable( std::string_view s ) noexcept
{
   return s == "40001" || s == "40P01";
}

namespace {

[[noreturn]] void fail( PGconn* c, const result& r, std::string_view doing )
{
   const char* state = r.get() != nullptr ? PQresultErrorField( r.get(), PG_DIAG_SQLSTATE ) : nullptr;
   const std::string sqlstate = state != nullptr ? state : "";
   std::string message = trimmed( r.get() != nullptr ? PQresultErrorMessage( r.get() ) : PQerrorMessage( c ) );
   if( message.empty() ) {
      message = trimmed( PQerrorMessage( c ) );
   }
   if( starts_with( message, "ERROR:  " ) ) {
      message = message.substr( 8 );
   }
   const bool lost = PQstatus( c ) != CONNECTION_OK;
   throw error( message + " (" + std::string( doing.substr( 0, 200 ) ) + ")", lost || sqlstate.empty() || !data_error( sqlstate ), sqlstate );
}

}  // namespace

void check( PGconn* c, const result& r, ExecStatusType expected, std::string_view doing )
{
   if( r.get() == nullptr || PQresultStatus( r.get() ) != expected ) {
      fail( c, r, doing );
   }
}

void check( PGconn* c, const result& r, ExecStatusType expected1, ExecStatusType expected2, std::string_view doing )
{
   if( r.get() == nullptr || ( PQresultStatus( r.get() ) != expected1 && PQresultStatus( r.get() ) != expected2 ) ) {
      fail( c, r, doing );
   }
}

double answer_timeout()
{
   static const double seconds = [] {
      const char* v = std::getenv( "BENCHLOG_PG_TIMEOUT" );
      if( v == nullptr || *v == '\0' ) {
         return 300.0;
      }
      char* end = nullptr;
      const double s = std::strtod( v, &end );
      // Not a number of seconds: the default rather than no limit at all.
      return ( *end != '\0' || !( s >= 0 ) ) ? 300.0 : s;
   }();
   return seconds;
}

void wait( PGconn* c, bool write, std::string_view doing )
{
   const double limit = answer_timeout();
   const auto start = std::chrono::steady_clock::now();
   for( ;; ) {
      int ms = -1;
      if( limit > 0 ) {
         const double left = limit - std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
         if( left <= 0 ) {
            const char* host = PQhost( c );
            const char* port = PQport( c );
            char seconds[ 32 ];
            std::snprintf( seconds, sizeof seconds, "%g", limit );
            throw error( std::string( "no answer from the server at " ) + ( host != nullptr && *host != '\0' ? host : "localhost" ) + ":" + ( port != nullptr ? port : "" ) + " for " + seconds +
                            " s (BENCHLOG_PG_TIMEOUT sets the limit) (" + std::string( doing.substr( 0, 200 ) ) + ")",
                         true );
         }
         ms = int( left * 1000 ) + 1;
      }
      pollfd p{ PQsocket( c ), short( write ? POLLIN | POLLOUT : POLLIN ), 0 };
      if( p.fd < 0 ) {
         return;   // the connection is gone: libpq reports it
      }
      const int n = ::poll( &p, 1, ms );
      if( n > 0 || ( n < 0 && errno != EINTR ) ) {
         return;
      }
   }
}

void flush( PGconn* c, std::string_view doing )
{
   for( int rc = PQflush( c ); rc == 1; rc = PQflush( c ) ) {
      wait( c, true, doing );
      // Read what the server sends meanwhile, so that neither side waits for the other.
      if( PQconsumeInput( c ) == 0 ) {
         return;
      }
   }
}

PGresult* next_result( PGconn* c, std::string_view doing )
{
   flush( c, doing );
   while( PQisBusy( c ) ) {
      wait( c, false, doing );
      if( PQconsumeInput( c ) == 0 ) {
         break;   // lost: PQgetResult returns the error
      }
   }
   return PQgetResult( c );
}

bool put_copy( PGconn* c, const char* bytes, std::size_t size, std::string_view doing )
{
   int rc = 0;
   while( ( rc = PQputCopyData( c, bytes, int( size ) ) ) == 0 ) {
      wait( c, true, doing );
      PQconsumeInput( c );
   }
   // A non-blocking libpq grows its buffer rather than refuse data: sent before the
   // next piece, so that memory stays bounded however slow the server is.
   if( rc == 1 ) {
      flush( c, doing );
   }
   return rc == 1;
}

void end_copy( PGconn* c, const char* failure, std::string_view doing )
{
   while( PQputCopyEnd( c, failure ) == 0 ) {
      wait( c, true, doing );
      PQconsumeInput( c );
   }
   flush( c, doing );
}

namespace {

// PQexec's answer, every wait bounded: the first error, else the last result.
result collect( PGconn* c, bool sent, std::string_view doing )
{
   if( !sent ) {
      return result();
   }
   result last;
   result failed;
   while( PGresult* r = next_result( c, doing ) ) {
      const auto status = PQresultStatus( r );
      const bool bad = status == PGRES_BAD_RESPONSE || status == PGRES_NONFATAL_ERROR || status == PGRES_FATAL_ERROR;
      if( bad && failed.get() == nullptr ) {
         failed = result( r );
      }
      else {
         last = result( r );
      }
      if( status == PGRES_COPY_IN || status == PGRES_COPY_OUT || status == PGRES_COPY_BOTH ) {
         break;   // the caller sends or reads the data
      }
   }
   return failed.get() != nullptr ? std::move( failed ) : std::move( last );
}

}  // namespace

result exec( PGconn* c, const std::string& sql, ExecStatusType expected, ExecStatusType also )
{
   const std::string doing = "while running: " + sql;
   result r = collect( c, PQsendQuery( c, sql.c_str() ) == 1, doing );
   check( c, r, expected, also == PGRES_EMPTY_QUERY ? expected : also, doing );
   return r;
}

result exec_params( PGconn* c, const std::string& sql, const std::vector< std::optional< std::string > >& params, ExecStatusType expected )
{
   std::vector< const char* > values;
   values.reserve( params.size() );
   for( const auto& p : params ) {
      values.push_back( p ? p->c_str() : nullptr );
   }
   const std::string doing = "while running: " + sql;
   result r = collect( c, PQsendQueryParams( c, sql.c_str(), int( values.size() ), nullptr, values.data(), nullptr, nullptr, 0 ) == 1, doing );
   check( c, r, expected, doing );
   return r;
}

void rollback( PGconn* c ) noexcept
{
   try {
      result r = collect( c, PQsendQuery( c, "ROLLBACK" ) == 1, "while running: ROLLBACK" );
   }
   catch( ... ) {
      // No answer: the server rolls back when the connection closes.
   }
}

std::string literal( PGconn* c, std::string_view text )
{
   char* e = PQescapeLiteral( c, text.data(), text.size() );
   if( e == nullptr ) {
      throw error( "cannot quote a literal: " + trimmed( PQerrorMessage( c ) ), false );
   }
   std::string out( e );
   PQfreemem( e );
   return out;
}

bool iequals( std::string_view a, std::string_view b ) noexcept
{
   if( a.size() != b.size() ) {
      return false;
   }
   for( std::size_t i = 0; i < a.size(); ++i ) {
      char x = a[ i ];
      char y = b[ i ];
      x = ( x >= 'A' && x <= 'Z' ) ? char( x + 32 ) : x;
      y = ( y >= 'A' && y <= 'Z' ) ? char( y + 32 ) : y;
      if( x != y ) {
         return false;
      }
   }
   return true;
}

std::string pg_name_of( std::string_view name )
{
   // NAMEDATALEN is 64: longer names would be cut, and two of them could meet.
   if( name.size() < 64 && name.find( '\0' ) == std::string_view::npos ) {
      return std::string( name );
   }
   return "benchlog_" + storage::sha256_hex( name ).substr( 0, 32 );
}

// "sqlite: TYPE" and, for a renamed column, a second line "name: NAME".
std::string column_comment( std::string_view declared_type, std::string_view name, std::string_view pg_name )
{
   std::string out = "sqlite: " + std::string( declared_type );
   if( name != pg_name ) {
      out += "\nname: " + std::string( name );
   }
   return out;
}

void read_comment( std::string_view comment, column& c )
{
   if( !starts_with( comment, "sqlite: " ) ) {
      return;
   }
   comment.remove_prefix( 8 );
   const std::size_t nl = comment.find( '\n' );
   c.declared_type = std::string( comment.substr( 0, nl ) );
   if( nl != std::string_view::npos && starts_with( comment.substr( nl + 1 ), "name: " ) ) {
      c.name = std::string( comment.substr( nl + 7 ) );
   }
}

bool normalize_real( std::string_view text, std::string& out )
{
   // Only an exponent can take a decimal number out of double's range.
   if( text.find_first_of( "eE" ) == std::string_view::npos ) {
      return false;
   }
   const std::string s( text );
   char* end = nullptr;
   errno = 0;
   const double v = std::strtod( s.c_str(), &end );
   if( end != s.c_str() + s.size() || errno != ERANGE ) {
      return false;
   }
   if( std::isinf( v ) ) {
      out = v > 0 ? "Infinity" : "-Infinity";
   }
   else {
      char buffer[ 32 ];
      out = std::string( format_shortest( v, buffer ) );
   }
   return true;
}

}  // namespace detail

}  // namespace benchlog::postgres
