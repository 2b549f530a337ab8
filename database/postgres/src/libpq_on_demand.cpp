// libpq loaded on first use. The benchlog executable carries the PostgreSQL back
// end, but linking libpq.so pulls in some 20 libraries (OpenSSL, GnuTLS, Kerberos,
// LDAP), all bound at start-up: 85 % of the start-up of every command, about
// 10 million instructions, postgres or not. These definitions of the libpq
// functions the back end calls take their place at link time and dlopen the
// real library the first time one of them runs.
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <libpq-fe.h>

namespace {

void* libpq()
{
   static void* const handle = [] {
      void* h = ::dlopen( "libpq.so.5", RTLD_NOW | RTLD_LOCAL );
      if( h == nullptr ) {
         std::fprintf( stderr, "benchlog: error: cannot load the PostgreSQL client library: %s\n", ::dlerror() );
         std::exit( 3 );   // exit_io: the database cannot be used
      }
      return h;
   }();
   return handle;
}

template< typename Function >
Function* resolve( Function* /*declared*/, const char* name )
{
   void* const f = ::dlsym( libpq(), name );
   if( f == nullptr ) {
      std::fprintf( stderr, "benchlog: error: the PostgreSQL client library has no %s\n", name );
      std::exit( 3 );
   }
   return reinterpret_cast< Function* >( f );
}

}  // namespace

// Each definition resolves its function once (a thread-safe static).
#define BENCHLOG_LIBPQ( RESULT, NAME, PARAMETERS, ARGUMENTS ) \
   extern "C" RESULT NAME PARAMETERS                         \
   {                                                         \
      static const auto real = resolve( &NAME, #NAME );      \
      return real ARGUMENTS;                                 \
   }

BENCHLOG_LIBPQ( void, PQclear, ( PGresult * res ), ( res ) )
BENCHLOG_LIBPQ( char*, PQcmdTuples, ( PGresult * res ), ( res ) )
BENCHLOG_LIBPQ( PGconn*, PQconnectdb, ( const char* conninfo ), ( conninfo ) )
BENCHLOG_LIBPQ( PGconn*, PQconnectdbParams, ( const char* const* keywords, const char* const* values, int expand_dbname ), ( keywords, values, expand_dbname ) )
BENCHLOG_LIBPQ( PQconninfoOption*, PQconninfo, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( void, PQconninfoFree, ( PQconninfoOption * options ), ( options ) )
BENCHLOG_LIBPQ( PQconninfoOption*, PQconninfoParse, ( const char* conninfo, char** errmsg ), ( conninfo, errmsg ) )
BENCHLOG_LIBPQ( int, PQconsumeInput, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( char*, PQdb, ( const PGconn* conn ), ( conn ) )
BENCHLOG_LIBPQ( char*, PQerrorMessage, ( const PGconn* conn ), ( conn ) )
BENCHLOG_LIBPQ( char*, PQescapeLiteral, ( PGconn * conn, const char* str, size_t len ), ( conn, str, len ) )
BENCHLOG_LIBPQ( PGresult*, PQexec, ( PGconn * conn, const char* query ), ( conn, query ) )
BENCHLOG_LIBPQ( void, PQfinish, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( int, PQflush, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( void, PQfreemem, ( void* ptr ), ( ptr ) )
BENCHLOG_LIBPQ( PGresult*, PQgetResult, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( int, PQgetisnull, ( const PGresult* res, int row, int field ), ( res, row, field ) )
BENCHLOG_LIBPQ( int, PQgetlength, ( const PGresult* res, int row, int field ), ( res, row, field ) )
BENCHLOG_LIBPQ( char*, PQgetvalue, ( const PGresult* res, int row, int field ), ( res, row, field ) )
BENCHLOG_LIBPQ( char*, PQhost, ( const PGconn* conn ), ( conn ) )
BENCHLOG_LIBPQ( int, PQisBusy, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( int, PQnfields, ( const PGresult* res ), ( res ) )
BENCHLOG_LIBPQ( int, PQntuples, ( const PGresult* res ), ( res ) )
BENCHLOG_LIBPQ( const char*, PQparameterStatus, ( const PGconn* conn, const char* name ), ( conn, name ) )
BENCHLOG_LIBPQ( char*, PQport, ( const PGconn* conn ), ( conn ) )
BENCHLOG_LIBPQ( int, PQputCopyData, ( PGconn * conn, const char* buffer, int bytes ), ( conn, buffer, bytes ) )
BENCHLOG_LIBPQ( int, PQputCopyEnd, ( PGconn * conn, const char* errormsg ), ( conn, errormsg ) )
BENCHLOG_LIBPQ( void, PQreset, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( char*, PQresultErrorField, ( const PGresult* res, int field ), ( res, field ) )
BENCHLOG_LIBPQ( char*, PQresultErrorMessage, ( const PGresult* res ), ( res ) )
BENCHLOG_LIBPQ( ExecStatusType, PQresultStatus, ( const PGresult* res ), ( res ) )
BENCHLOG_LIBPQ( int, PQsendQuery, ( PGconn * conn, const char* query ), ( conn, query ) )
BENCHLOG_LIBPQ( int, PQsendQueryParams, ( PGconn * conn, const char* command, int n, const Oid* types, const char* const* values, const int* lengths, const int* formats, int result_format ), ( conn, command, n, types, values, lengths, formats, result_format ) )
BENCHLOG_LIBPQ( PQnoticeProcessor, PQsetNoticeProcessor, ( PGconn * conn, PQnoticeProcessor proc, void* arg ), ( conn, proc, arg ) )
BENCHLOG_LIBPQ( int, PQsetSingleRowMode, ( PGconn * conn ), ( conn ) )
BENCHLOG_LIBPQ( int, PQsetnonblocking, ( PGconn * conn, int arg ), ( conn, arg ) )
BENCHLOG_LIBPQ( int, PQsocket, ( const PGconn* conn ), ( conn ) )
BENCHLOG_LIBPQ( ConnStatusType, PQstatus, ( const PGconn* conn ), ( conn ) )
BENCHLOG_LIBPQ( char*, PQuser, ( const PGconn* conn ), ( conn ) )
