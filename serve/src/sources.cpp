#include "sources.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <map>

#include "benchlog/backends.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/value.hpp"
#include "benchlog/storage.hpp"

namespace benchlog::serve::detail {

namespace {

constexpr double nan = std::numeric_limits< double >::quiet_NaN();

}  // namespace

std::int64_t now_ms()
{
   return std::chrono::duration_cast< std::chrono::milliseconds >( std::chrono::steady_clock::now().time_since_epoch() ).count();
}

double parse_value( const std::string& s )
{
   // By the rule of benchlog merge (benchlog::read_stored_text), as the report reads it:
   // a comma decimal is text until `benchlog migrate` repairs it.
   const stored_text v = read_stored_text( s, value_kind::unknown );
   switch( v.t ) {
      case stored_text::tag::boolean_word:
      case stored_text::tag::number:
         return v.number;
      case stored_text::tag::null:
      case stored_text::tag::nonfinite:
      case stored_text::tag::comma_decimal:
      case stored_text::tag::text:
         break;
   }
   return nan;
}

namespace {

class sqlite_cursor : public cursor {
public:
   explicit sqlite_cursor( const sqlite::statement& s ) : m_s( s ) {}
   bool null( int i ) const override { return m_s.is_null( i ); }
   std::int64_t integer( int i ) const override { return m_s.int64( i ); }
   double real( int i ) const override
   {
      switch( sqlite3_column_type( m_s.get(), i ) ) {
         case SQLITE_INTEGER:
         case SQLITE_FLOAT: return m_s.real( i );
         case SQLITE_TEXT: return parse_value( text( i ) );
         default: return nan;
      }
   }
   std::string text( int i ) const override { return m_s.text( i ); }

private:
   const sqlite::statement& m_s;
};

// SQLite through the one SQLite layer, opened read-only and untrusted (no trigger or
// view runs, limits on values and SQL), plus a deadline per query (the progress
// handler) and checks of the file before use.
class sqlite_source : public store::source {
public:
   sqlite_source( const std::string& path, const limits& l, bool untrusted ) : m_limits( l )
   {
      struct stat st {};
      if( ::stat( path.c_str(), &st ) != 0 || !S_ISREG( st.st_mode ) ) {
         throw store_error( "cannot open database " + path + ": no such file", false );
      }
      if( l.max_bytes > 0 && static_cast< std::uint64_t >( st.st_size ) > l.max_bytes ) {
         throw store_error( "the database is larger than the limit of " + std::to_string( l.max_bytes ) + " bytes", true );
      }
      auto o = sqlite::untrusted_read_only();
      o.busy_timeout_ms = 2000;
      try {
         m_conn = std::make_unique< sqlite::connection >( path, o );
      }
      catch( const sqlite::error& e ) {
         const bool content = e.code() == SQLITE_NOTADB || e.code() == SQLITE_CORRUPT;
         throw store_error( std::string( content ? "not an SQLite database: " : "" ) + e.what(), content );
      }
      sqlite3* db = m_conn->get();
      sqlite3_limit( db, SQLITE_LIMIT_EXPR_DEPTH, 200 );
      sqlite3_progress_handler( db, 20000, &sqlite_source::on_progress, this );
      std::int64_t pages = 0, page_size = 0;
      query( "PRAGMA page_count", {}, [ & ]( const cursor& c ) { pages = c.integer( 0 ); } );
      query( "PRAGMA page_size", {}, [ & ]( const cursor& c ) { page_size = c.integer( 0 ); } );
      if( l.max_bytes > 0 && static_cast< std::uint64_t >( pages ) * static_cast< std::uint64_t >( page_size ) > l.max_bytes ) {
         throw store_error( "the database declares " + std::to_string( pages ) + " pages of " + std::to_string( page_size ) + " bytes, more than the limit of " + std::to_string( l.max_bytes ) + " bytes", true );
      }
      if( untrusted ) {
         std::string result;
         query( "PRAGMA quick_check(1)", {}, [ & ]( const cursor& c ) { result = c.text( 0 ); } );
         if( result != "ok" ) {
            throw store_error( "the database is corrupt (quick_check: " + result + ")", true );
         }
      }
      // The tables must be tables: a view or a virtual table named runs is refused.
      std::map< std::string, std::string > types;
      query( "SELECT name, type, sql FROM sqlite_master", {}, [ & ]( const cursor& c ) { types[ c.text( 0 ) ] = c.text( 1 ) == "table" && c.text( 2 ).rfind( "CREATE VIRTUAL", 0 ) == 0 ? "virtual table" : c.text( 1 ); } );
      for( const char* t : { "experiments", "plannerConfigs", "runs" } ) {
         if( types.count( t ) == 0 ) {
            throw store_error( std::string( "not a benchmark database: no table " ) + t + ( types.count( "planner_configs" ) || types.count( "known_planner_configs" ) ? " (an older layout: `benchlog migrate` converts it)" : "" ), true );
         }
      }
      for( const char* t : { "experiments", "plannerConfigs", "runs", "enums", "progress" } ) {
         if( types.count( t ) != 0 && types[ t ] != "table" ) {
            throw store_error( std::string( "not a benchmark database: " ) + t + " is a " + types[ t ] + ", not a table", true );
         }
      }
   }

   std::string placeholder( int /*i*/ ) const override { return "?"; }

   std::vector< std::pair< std::string, std::string > > columns( const std::string& table ) override
   {
      std::vector< std::pair< std::string, std::string > > out;
      try {
         for( const auto& c : sqlite::table_columns( m_conn->get(), table ) ) {
            out.emplace_back( c.name, c.type );
         }
      }
      catch( const sqlite::error& e ) {
         throw store_error( std::string( "cannot read the database: " ) + e.what(), true );
      }
      if( out.size() > m_limits.max_columns ) {
         throw store_error( "table " + table + " has more than " + std::to_string( m_limits.max_columns ) + " columns", true );
      }
      return out;
   }

   void query( const std::string& sql, const std::vector< std::int64_t >& params, const row_function& row ) override
   {
      m_deadline = now_ms() + m_limits.query_ms;
      try {
         sqlite::statement s( m_conn->get(), sql );
         for( std::size_t i = 0; i < params.size(); ++i ) {
            s.bind( static_cast< int >( i + 1 ), params[ i ] );
         }
         const sqlite_cursor c( s );
         while( s.step() ) {
            row( c );
         }
      }
      catch( const sqlite::error& e ) {
         if( e.code() == SQLITE_INTERRUPT ) {
            throw store_error( "the query took longer than the limit of " + std::to_string( m_limits.query_ms ) + " ms", true );
         }
         throw store_error( std::string( "cannot read the database: " ) + e.what(), true );
      }
   }

private:
   static int on_progress( void* self ) { return now_ms() > static_cast< sqlite_source* >( self )->m_deadline ? 1 : 0; }

   limits m_limits;
   std::unique_ptr< sqlite::connection > m_conn;
   std::atomic< std::int64_t > m_deadline{ 0 };
};

class backend_cursor : public cursor {
public:
   explicit backend_cursor( storage::statement& s ) : m_s( s ) {}
   bool null( int i ) const override { return m_s.column_is_null( i ); }
   std::int64_t integer( int i ) const override { return m_s.column_int( i ); }
   double real( int i ) const override { return null( i ) ? nan : parse_value( m_s.column_text( i ) ); }
   std::string text( int i ) const override { return null( i ) ? std::string() : m_s.column_text( i ); }

private:
   storage::statement& m_s;
};

// PostgreSQL through the storage back end (storage::open_backend; it maps long column
// names); the server's statement_timeout bounds each query.
class postgres_source : public store::source {
public:
   postgres_source( const std::string& target, const limits& l )
   {
      try {
         m_backend = storage::open_backend( target );
         m_backend->execute( "SET statement_timeout = " + std::to_string( l.query_ms ) );
         m_backend->execute( "SET default_transaction_read_only = on" );
      }
      catch( const std::exception& e ) {
         throw store_error( e.what(), false );
      }
   }
   std::string placeholder( int i ) const override { return "$" + std::to_string( i ); }
   std::vector< std::pair< std::string, std::string > > columns( const std::string& table ) override
   {
      static const std::map< std::string, storage::table > tables = { { "experiments", storage::table::experiments }, { "plannerConfigs", storage::table::planner_configs }, { "enums", storage::table::enums }, { "runs", storage::table::runs }, { "progress", storage::table::progress } };
      std::vector< std::pair< std::string, std::string > > out;
      try {
         for( const auto& c : m_backend->table_columns( tables.at( table ) ) ) {
            out.emplace_back( c.name, c.declared_type );
         }
      }
      catch( const std::exception& e ) {
         throw store_error( std::string( "cannot read the database: " ) + e.what(), false );
      }
      return out;
   }
   void query( const std::string& sql, const std::vector< std::int64_t >& params, const row_function& row ) override
   {
      try {
         auto s = m_backend->prepare( sql );
         for( std::size_t i = 0; i < params.size(); ++i ) {
            s->bind_int( static_cast< int >( i + 1 ), params[ i ] );
         }
         backend_cursor c( *s );
         while( s->step() ) {
            row( c );
         }
      }
      catch( const store_error& ) {
         throw;
      }
      catch( const std::exception& e ) {
         throw store_error( std::string( "cannot read the database: " ) + e.what(), false );
      }
   }
   bool live() const override { return true; }

private:
   std::unique_ptr< storage::backend > m_backend;
};

}  // namespace

std::unique_ptr< store::source > open_source( const std::string& target, const limits& l, bool untrusted )
{
   if( storage::is_postgres_target( target ) ) {
      if( !storage::postgres_available() ) {
         throw store_error( "this benchlog was built without PostgreSQL", false );
      }
      return std::make_unique< postgres_source >( target, l );
   }
   return std::make_unique< sqlite_source >( target, l, untrusted );
}

}  // namespace benchlog::serve::detail
