#include "sqlite_util.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace benchlog::migrate::detail {

std::string quote( std::string_view identifier )
{
   std::string out = "\"";
   for( const char c : identifier ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   out += '"';
   return out;
}

std::string quote_literal( std::string_view text )
{
   std::string out = "'";
   for( const char c : text ) {
      out += c;
      if( c == '\'' ) {
         out += '\'';
      }
   }
   out += '\'';
   return out;
}

void fail( sqlite3* db, int rc, const std::string& context )
{
   const int primary = rc & 0xff;
   std::string message = context.empty() ? std::string() : context + ": ";
   message += ( db != nullptr && sqlite3_errcode( db ) != SQLITE_OK ) ? sqlite3_errmsg( db ) : sqlite3_errstr( rc );
   if( primary == SQLITE_NOTADB ) {
      throw error( error::reason::not_a_database, message );
   }
   throw error( error::reason::io, message );
}

statement::statement( sqlite3* db, const std::string& sql )
   : m_db( db ),
     m_sql( sql )
{
   const int rc = sqlite3_prepare_v2( db, sql.c_str(), int( sql.size() ), &m_stmt, nullptr );
   if( rc != SQLITE_OK ) {
      fail( db, rc, "" );
   }
}

statement::~statement()
{
   sqlite3_finalize( m_stmt );
}

bool statement::step()
{
   const int rc = sqlite3_step( m_stmt );
   if( rc == SQLITE_ROW ) {
      return true;
   }
   if( rc == SQLITE_DONE ) {
      return false;
   }
   fail( m_db, rc, "" );
}

void statement::reset()
{
   sqlite3_reset( m_stmt );
   sqlite3_clear_bindings( m_stmt );
}

statement& statement::bind( int index, std::int64_t value )
{
   sqlite3_bind_int64( m_stmt, index, value );
   return *this;
}

statement& statement::bind( int index, double value )
{
   sqlite3_bind_double( m_stmt, index, value );
   return *this;
}

statement& statement::bind( int index, std::string_view value )
{
   sqlite3_bind_text( m_stmt, index, value.data(), int( value.size() ), SQLITE_TRANSIENT );
   return *this;
}

statement& statement::bind_null( int index )
{
   sqlite3_bind_null( m_stmt, index );
   return *this;
}

statement& statement::bind_value( int index, const sqlite3_value* value )
{
   sqlite3_bind_value( m_stmt, index, value );
   return *this;
}

int statement::columns() const noexcept
{
   return sqlite3_column_count( m_stmt );
}

bool statement::is_null( int index ) const noexcept
{
   return sqlite3_column_type( m_stmt, index ) == SQLITE_NULL;
}

std::int64_t statement::int64( int index ) const noexcept
{
   return sqlite3_column_int64( m_stmt, index );
}

double statement::real( int index ) const noexcept
{
   return sqlite3_column_double( m_stmt, index );
}

std::string statement::text( int index ) const
{
   const unsigned char* p = sqlite3_column_text( m_stmt, index );
   return p == nullptr ? std::string() : std::string( reinterpret_cast< const char* >( p ), std::size_t( sqlite3_column_bytes( m_stmt, index ) ) );
}

sqlite3_value* statement::value( int index ) const noexcept
{
   return sqlite3_column_value( m_stmt, index );
}

void exec( sqlite3* db, const std::string& sql )
{
   char* message = nullptr;
   const int rc = sqlite3_exec( db, sql.c_str(), nullptr, nullptr, &message );
   if( rc != SQLITE_OK ) {
      sqlite3_free( message );
      fail( db, rc, "" );
   }
}

std::int64_t query_int( sqlite3* db, const std::string& sql )
{
   statement s( db, sql );
   return s.step() ? s.int64( 0 ) : 0;
}

std::optional< std::string > query_text( sqlite3* db, const std::string& sql )
{
   statement s( db, sql );
   if( s.step() && !s.is_null( 0 ) ) {
      return s.text( 0 );
   }
   return std::nullopt;
}

std::vector< std::string > table_names( sqlite3* db, const std::string& schema )
{
   statement s( db, "SELECT name FROM " + quote( schema ) + ".sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite\\_%' ESCAPE '\\' ORDER BY rowid" );
   std::vector< std::string > out;
   while( s.step() ) {
      out.push_back( s.text( 0 ) );
   }
   return out;
}

bool has_table( sqlite3* db, const std::string& table, const std::string& schema )
{
   statement s( db, "SELECT 1 FROM " + quote( schema ) + ".sqlite_master WHERE type = 'table' AND name = ?1" );
   s.bind( 1, table );
   return s.step();
}

std::vector< column_info > table_info( sqlite3* db, const std::string& table, const std::string& schema )
{
   statement s( db, "SELECT name, type, \"notnull\", pk FROM pragma_table_info(?1, ?2) ORDER BY cid" );
   s.bind( 1, table ).bind( 2, schema );
   std::vector< column_info > out;
   while( s.step() ) {
      out.push_back( { s.text( 0 ), s.text( 1 ), s.int64( 2 ) != 0, int( s.int64( 3 ) ) } );
   }
   return out;
}

std::optional< std::string > create_sql( sqlite3* db, const std::string& name, const std::string& schema )
{
   statement s( db, "SELECT sql FROM " + quote( schema ) + ".sqlite_master WHERE name = ?1" );
   s.bind( 1, name );
   if( s.step() && !s.is_null( 0 ) ) {
      return s.text( 0 );
   }
   return std::nullopt;
}

int user_version( sqlite3* db, const std::string& schema )
{
   return int( query_int( db, "PRAGMA " + quote( schema ) + ".user_version" ) );
}

std::vector< schema_object > views( sqlite3* db )
{
   statement s( db, "SELECT name, sql FROM main.sqlite_master WHERE type = 'view' AND sql IS NOT NULL ORDER BY rowid" );
   std::vector< schema_object > out;
   while( s.step() ) {
      out.push_back( { s.text( 0 ), s.text( 1 ) } );
   }
   return out;
}

std::vector< schema_object > triggers_and_indexes_of( sqlite3* db, const std::string& table )
{
   statement s( db, "SELECT name, sql FROM main.sqlite_master WHERE type IN ('index', 'trigger') AND tbl_name = ?1 AND sql IS NOT NULL ORDER BY rowid" );
   s.bind( 1, table );
   std::vector< schema_object > out;
   while( s.step() ) {
      out.push_back( { s.text( 0 ), s.text( 1 ) } );
   }
   return out;
}

namespace {

// Checks the file before SQLite sees it, so that the errors are clear and a
// file that is not a database is never touched.
void check_file( const std::string& path, open_mode mode )
{
   struct stat st{};
   if( ::stat( path.c_str(), &st ) != 0 ) {
      if( mode == open_mode::create && errno == ENOENT ) {
         return;
      }
      throw error( error::reason::io, path + ": " + std::strerror( errno ) );
   }
   if( S_ISDIR( st.st_mode ) ) {
      throw error( error::reason::io, path + ": is a directory" );
   }
   if( st.st_size > 0 && !is_sqlite_file( path ) ) {
      std::ifstream in( path, std::ios::binary );
      if( !in ) {
         throw error( error::reason::io, path + ": cannot read the file" );
      }
      throw error( error::reason::not_a_database, path + ": not an SQLite database" );
   }
   if( mode != open_mode::read_only ) {
      // Root may write anything: honour the permission bits all the same.
      if( ( st.st_mode & ( S_IWUSR | S_IWGRP | S_IWOTH ) ) == 0 || ::access( path.c_str(), W_OK ) != 0 ) {
         throw error( error::reason::io, path + ": the file is read-only" );
      }
   }
}

}  // namespace

connection open_database( const std::string& path, open_mode mode, bool untrusted )
{
   check_file( path, mode );
   benchlog::sqlite::open_options o;
   o.read_only = mode == open_mode::read_only;
   o.create = mode == open_mode::create;
   o.untrusted = untrusted || o.read_only;
   o.foreign_keys = false;   // a table rebuilt by DROP and RENAME must not cascade
   try {
      connection db( path, o );
      // Reading the schema is what detects a damaged header.
      query_int( db.get(), "SELECT count(*) FROM main.sqlite_master" );
      if( mode != open_mode::read_only && sqlite3_db_readonly( db.get(), "main" ) == 1 ) {
         throw error( error::reason::io, path + ": the file is read-only" );
      }
      return db;
   }
   catch( const benchlog::sqlite::error& e ) {
      throw error( e.code() == SQLITE_NOTADB ? error::reason::not_a_database : error::reason::io, path + ": " + e.what() );
   }
}

connection open_temporary()
{
   try {
      benchlog::sqlite::open_options o;
      o.foreign_keys = false;
      return benchlog::sqlite::open_temporary( o );
   }
   catch( const benchlog::sqlite::error& e ) {
      throw error( error::reason::io, std::string( "temporary database: " ) + e.what() );
   }
}

void copy_database( sqlite3* from, sqlite3* to, const std::string& context )
{
   try {
      benchlog::sqlite::copy_database( from, to, context );
   }
   catch( const benchlog::sqlite::error& e ) {
      throw error( e.code() == SQLITE_NOTADB ? error::reason::not_a_database : error::reason::io, context + ": " + e.what() );
   }
}

transaction::transaction( sqlite3* db, bool immediate )
   : m_db( db )
{
   exec( db, immediate ? "BEGIN IMMEDIATE" : "BEGIN" );
   m_open = true;
}

transaction::~transaction()
{
   if( m_open && sqlite3_get_autocommit( m_db ) == 0 ) {
      sqlite3_exec( m_db, "ROLLBACK", nullptr, nullptr, nullptr );
   }
}

void transaction::commit()
{
   exec( m_db, "COMMIT" );
   m_open = false;
}

}  // namespace benchlog::migrate::detail
