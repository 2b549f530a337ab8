#include "benchlog/backends.hpp"

#include "benchlog/sqlite.hpp"

#ifdef BENCHLOG_HAVE_POSTGRESQL
#include "benchlog/postgres.hpp"
#endif

namespace benchlog::storage {

namespace {

// A back end that owns its connection (bases are built in order: the connection first).
template< typename Connection, typename Backend >
struct connection_holder {
   template< typename... Args >
   explicit connection_holder( Args&&... args ) : connection( std::forward< Args >( args )... ) {}
   Connection connection;
};

template< typename Connection, typename Backend >
class owning_backend : private connection_holder< Connection, Backend >, public Backend {
public:
   template< typename... Args >
   explicit owning_backend( Args&&... args ) : connection_holder< Connection, Backend >( std::forward< Args >( args )... ), Backend( this->connection ) {}
};

}  // namespace

bool is_postgres_target( std::string_view target ) noexcept
{
   for( std::string_view prefix : { "postgresql://", "postgres://", "pg:" } ) {
      if( target.substr( 0, prefix.size() ) == prefix ) {
         return true;
      }
   }
   return false;
}

bool postgres_available() noexcept
{
#ifdef BENCHLOG_HAVE_POSTGRESQL
   return true;
#else
   return false;
#endif
}

std::string shown_target( const std::string& target )
{
   std::string out = target;
   const std::size_t scheme = out.find( "://" );
   if( scheme != std::string::npos ) {
      const std::size_t at = out.find( '@', scheme + 3 );
      const std::size_t colon = out.find( ':', scheme + 3 );
      if( at != std::string::npos && colon != std::string::npos && colon < at ) {
         out.replace( colon + 1, at - colon - 1, "***" );
      }
   }
   for( std::size_t p = out.find( "password=" ); p != std::string::npos; p = out.find( "password=", p + 1 ) ) {
      const std::size_t end = out.find_first_of( " &", p );
      out.replace( p + 9, ( end == std::string::npos ? out.size() : end ) - p - 9, "***" );
   }
   return out;
}

postgres_unavailable::postgres_unavailable( const std::string& target )
   : database_error( shown_target( target ) + ": this benchlog was built without PostgreSQL (libpq-dev missing or -DBENCHLOG_POSTGRESQL=OFF)", true, kind::usage )
{}

std::unique_ptr< backend > open_backend( const std::string& target, const sqlite::open_options& sqlite_options )
{
   if( is_postgres_target( target ) ) {
#ifdef BENCHLOG_HAVE_POSTGRESQL
      return std::make_unique< owning_backend< postgres::connection, postgres::backend > >( target );
#else
      throw postgres_unavailable( target );
#endif
   }
   return std::make_unique< owning_backend< sqlite::connection, sqlite::backend > >( target, sqlite_options );
}

}  // namespace benchlog::storage
