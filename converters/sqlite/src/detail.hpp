// Thin RAII helpers over the SQLite C API for the back end's own queries.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "benchlog/sqlite.hpp"

namespace benchlog::sqlite::detail {

[[noreturn]] inline void fail( sqlite3* db, int rc, std::string_view doing )
{
   std::string message = sqlite3_errmsg( db );
   if( message == "not an error" || message.empty() ) {
      message = sqlite3_errstr( rc );
   }
   throw error( message + " (" + std::string( doing ) + ")", rc & 0xff );
}

inline void exec( sqlite3* db, const std::string& sql )
{
   char* message = nullptr;
   const int rc = sqlite3_exec( db, sql.c_str(), nullptr, nullptr, &message );
   if( rc != SQLITE_OK ) {
      std::string text = message != nullptr ? message : sqlite3_errstr( rc );
      sqlite3_free( message );
      const std::size_t cut = sql.find( '\n' );
      throw error( text + " (while running: " + ( cut == std::string::npos ? sql : sql.substr( 0, cut ) + " ..." ) + ")", rc & 0xff );
   }
}

class stmt {
public:
   stmt( sqlite3* db, std::string_view sql ) : m_db( db )
   {
      const int rc = sqlite3_prepare_v2( db, sql.data(), int( sql.size() ), &m_stmt, nullptr );
      if( rc != SQLITE_OK ) {
         fail( db, rc, "while preparing: " + std::string( sql.substr( 0, 120 ) ) );
      }
   }
   ~stmt() { sqlite3_finalize( m_stmt ); }
   stmt( const stmt& ) = delete;
   stmt& operator=( const stmt& ) = delete;

   void bind_text( int i, std::string_view v ) { check( sqlite3_bind_text( m_stmt, i, v.data(), int( v.size() ), SQLITE_STATIC ) ); }
   void bind_int( int i, std::int64_t v ) { check( sqlite3_bind_int64( m_stmt, i, v ) ); }
   bool step()
   {
      const int rc = sqlite3_step( m_stmt );
      if( rc == SQLITE_ROW ) {
         return true;
      }
      if( rc != SQLITE_DONE ) {
         fail( m_db, rc, std::string( "while running: " ) + sqlite3_sql( m_stmt ) );
      }
      return false;
   }
   std::int64_t column_int( int i ) { return sqlite3_column_int64( m_stmt, i ); }
   bool column_is_null( int i ) { return sqlite3_column_type( m_stmt, i ) == SQLITE_NULL; }
   std::string column_text( int i )
   {
      const auto* p = sqlite3_column_text( m_stmt, i );
      return p == nullptr ? std::string() : std::string( reinterpret_cast< const char* >( p ), std::size_t( sqlite3_column_bytes( m_stmt, i ) ) );
   }
   sqlite3_stmt* get() const noexcept { return m_stmt; }

private:
   void check( int rc )
   {
      if( rc != SQLITE_OK ) {
         fail( m_db, rc, "while binding a value" );
      }
   }
   sqlite3* m_db;
   sqlite3_stmt* m_stmt = nullptr;
};

// ASCII case-insensitive equality, as SQLite compares identifiers.
inline bool iequals( std::string_view a, std::string_view b ) noexcept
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

}  // namespace benchlog::sqlite::detail
