// The connection, errors and the small helpers of detail.hpp.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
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
   m_conn = PQconnectdb( m_conninfo.c_str() );
   if( m_conn == nullptr || PQstatus( m_conn ) != CONNECTION_OK ) {
      const std::string why = m_conn != nullptr ? trimmed( PQerrorMessage( m_conn ) ) : "out of memory";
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
   // Bytes of a log go to the server unchanged; the server still checks them
   // against its encoding (a UTF8 database refuses invalid UTF-8: SQL_ASCII keeps all).
   const char* server = PQparameterStatus( m_conn, "server_encoding" );
   if( server != nullptr && PQsetClientEncoding( m_conn, server ) != 0 ) {
      throw error( "cannot set the client encoding to " + std::string( server ) + ": " + trimmed( PQerrorMessage( m_conn ) ), true );
   }
   // Shortest exact text for doubles (PostgreSQL 12 and later), no notices, and
   // nothing of the session's search_path games: the tables are the first schema's.
   execute( "SET extra_float_digits = 1; SET client_min_messages = warning; SET standard_conforming_strings = on" );
   m_display = display_of( m_conninfo, m_conn );
}

void connection::execute( const std::string& sql )
{
   detail::exec( m_conn, sql );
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

result exec( PGconn* c, const std::string& sql, ExecStatusType expected )
{
   result r( PQexec( c, sql.c_str() ) );
   check( c, r, expected, "while running: " + sql );
   return r;
}

result exec_params( PGconn* c, const std::string& sql, const std::vector< std::optional< std::string > >& params, ExecStatusType expected )
{
   std::vector< const char* > values;
   values.reserve( params.size() );
   for( const auto& p : params ) {
      values.push_back( p ? p->c_str() : nullptr );
   }
   result r( PQexecParams( c, sql.c_str(), int( values.size() ), nullptr, values.data(), nullptr, nullptr, 0 ) );
   check( c, r, expected, "while running: " + sql );
   return r;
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
