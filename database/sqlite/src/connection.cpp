// The one place that opens an SQLite database (sqlite3_open_v2) and its settings.
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>

#include "benchlog/sqlite_connection.hpp"

namespace benchlog::sqlite {

namespace {

void configure( sqlite3* db, const open_options& options )
{
   sqlite3_extended_result_codes( db, 1 );
   // Misspelt identifiers must fail, not turn into strings; hostile databases
   // must not reach functions through their views or triggers.
   sqlite3_db_config( db, SQLITE_DBCONFIG_DQS_DML, 0, nullptr );
   sqlite3_db_config( db, SQLITE_DBCONFIG_DQS_DDL, 0, nullptr );
   sqlite3_db_config( db, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr );
   sqlite3_db_config( db, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr );
   sqlite3_db_config( db, SQLITE_DBCONFIG_ENABLE_LOAD_EXTENSION, 0, nullptr );
   // The layout has no triggers: one in a file is not ours and never fires
   // (foreign key actions still do).
   sqlite3_db_config( db, SQLITE_DBCONFIG_ENABLE_TRIGGER, 0, nullptr );
   sqlite3_busy_timeout( db, options.busy_timeout_ms );
   if( options.untrusted ) {
      // Nothing of the file's schema runs: its views cannot be read either (a
      // reader names tables only).
      sqlite3_db_config( db, SQLITE_DBCONFIG_ENABLE_VIEW, 0, nullptr );
      sqlite3_limit( db, SQLITE_LIMIT_LENGTH, untrusted_max_length );
      sqlite3_limit( db, SQLITE_LIMIT_SQL_LENGTH, untrusted_max_sql_length );
      sqlite3_limit( db, SQLITE_LIMIT_ATTACHED, 0 );
      exec( db, "PRAGMA cell_size_check = ON" );
      if( options.read_only ) {
         exec( db, "PRAGMA query_only = ON" );
      }
      // Reading the schema is what detects a file that is not a database or a
      // damaged header, here rather than at the first query.
      statement s( db, "SELECT count(*) FROM main.sqlite_master" );
      s.step();
   }
   if( options.foreign_keys ) {
      exec( db, "PRAGMA foreign_keys = ON" );
   }
   if( !options.read_only ) {
      // EXTRA, not FULL: in DELETE journal mode a commit ends with the journal's
      // unlink, which FULL does not sync; a power cut soon after could bring the
      // journal back and the next open roll the committed logs back (tests/durability,
      // spec/database.md "Durable once committed").
      exec( db, "PRAGMA synchronous = EXTRA" );
   }
}

}  // namespace

error::error( const std::string& message, int sqlite_code )
   : storage::database_error( message, !( sqlite_code == SQLITE_CONSTRAINT || sqlite_code == SQLITE_TOOBIG || sqlite_code == SQLITE_MISMATCH || sqlite_code == SQLITE_RANGE || sqlite_code == SQLITE_ERROR ) ), m_code( sqlite_code )
{}

connection::connection( const std::string& path, const open_options& options )
{
   // Allocation statistics cost a global mutex per malloc; benchlog never reads
   // them. Only possible before SQLite initializes (later calls are refused).
   static const int no_statistics = sqlite3_config( SQLITE_CONFIG_MEMSTATUS, 0 );
   static_cast< void >( no_statistics );
   int flags = options.read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
   if( options.create && !options.read_only ) {
      flags |= SQLITE_OPEN_CREATE;
   }
   const int rc = sqlite3_open_v2( path.c_str(), &m_db, flags | SQLITE_OPEN_NOMUTEX, nullptr );
   if( rc != SQLITE_OK ) {
      const std::string message = m_db != nullptr ? sqlite3_errmsg( m_db ) : sqlite3_errstr( rc );
      sqlite3_close_v2( m_db );
      m_db = nullptr;
      throw error( "cannot open database " + path + ": " + message, rc & 0xff );
   }
   try {
      configure( m_db, options );
   }
   catch( const error& e ) {
      sqlite3_close_v2( m_db );
      m_db = nullptr;
      throw error( "cannot open database " + path + ": " + e.what(), e.code() );
   }
}

connection::~connection()
{
   sqlite3_close_v2( m_db );
}

connection::connection( connection&& other ) noexcept
   : m_db( other.m_db )
{
   other.m_db = nullptr;
}

connection& connection::operator=( connection&& other ) noexcept
{
   if( this != &other ) {
      sqlite3_close_v2( m_db );
      m_db = other.m_db;
      other.m_db = nullptr;
   }
   return *this;
}

void connection::execute( const std::string& sql )
{
   exec( m_db, sql );
}

connection open_temporary( const open_options& options )
{
   return connection( "", options );
}

void fail( sqlite3* db, int rc, std::string_view doing )
{
   std::string message = db != nullptr ? sqlite3_errmsg( db ) : std::string();
   if( message == "not an error" || message.empty() ) {
      message = sqlite3_errstr( rc );
   }
   throw error( message + " (" + std::string( doing ) + ")", rc & 0xff );
}

void exec( sqlite3* db, const std::string& sql )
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

statement::statement( sqlite3* db, std::string_view sql )
   : m_db( db )
{
   const int rc = sqlite3_prepare_v2( db, sql.data(), int( sql.size() ), &m_stmt, nullptr );
   if( rc != SQLITE_OK ) {
      fail( db, rc, "while preparing: " + std::string( sql.substr( 0, 120 ) ) );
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
   if( rc != SQLITE_DONE ) {
      const char* sql = sqlite3_sql( m_stmt );
      fail( m_db, rc, std::string( "while running: " ) + ( sql != nullptr ? sql : "" ) );
   }
   return false;
}

void statement::reset()
{
   sqlite3_reset( m_stmt );
   sqlite3_clear_bindings( m_stmt );
}

void statement::check( int rc, const char* doing )
{
   if( rc != SQLITE_OK ) {
      fail( m_db, rc, doing );
   }
}

statement& statement::bind( int index, std::int64_t value )
{
   check( sqlite3_bind_int64( m_stmt, index, value ), "while binding a value" );
   return *this;
}

statement& statement::bind( int index, double value )
{
   check( sqlite3_bind_double( m_stmt, index, value ), "while binding a value" );
   return *this;
}

statement& statement::bind( int index, std::string_view value )
{
   check( sqlite3_bind_text( m_stmt, index, value.data(), int( value.size() ), SQLITE_TRANSIENT ), "while binding a value" );
   return *this;
}

statement& statement::bind_null( int index )
{
   check( sqlite3_bind_null( m_stmt, index ), "while binding a value" );
   return *this;
}

statement& statement::bind_value( int index, const sqlite3_value* value )
{
   check( sqlite3_bind_value( m_stmt, index, value ), "while binding a value" );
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
   return std::string( text_view( index ) );
}

std::string_view statement::text_view( int index ) const noexcept
{
   const unsigned char* p = sqlite3_column_text( m_stmt, index );
   return p == nullptr ? std::string_view() : std::string_view( reinterpret_cast< const char* >( p ), std::size_t( sqlite3_column_bytes( m_stmt, index ) ) );
}

sqlite3_value* statement::value( int index ) const noexcept
{
   return sqlite3_column_value( m_stmt, index );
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

std::string quote( std::string_view identifier )
{
   return storage::quote_identifier( identifier );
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
   statement s( db, "SELECT 1 FROM " + quote( schema ) + ".sqlite_master WHERE type = 'table' AND name = ?1 COLLATE NOCASE" );
   s.bind( 1, table );
   return s.step();
}

std::vector< table_column > table_columns( sqlite3* db, const std::string& table, const std::string& schema )
{
   statement s( db, "SELECT name, type, \"notnull\", pk FROM pragma_table_info(?1, ?2) ORDER BY cid" );
   s.bind( 1, table ).bind( 2, schema );
   std::vector< table_column > out;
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

bool is_sqlite_file( const std::string& path )
{
   static constexpr char magic[ 16 ] = { 'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f', 'o', 'r', 'm', 'a', 't', ' ', '3', '\0' };
   std::FILE* f = std::fopen( path.c_str(), "rb" );
   if( f == nullptr ) {
      return false;
   }
   char header[ 16 ] = {};
   const std::size_t n = std::fread( header, 1, sizeof( header ), f );
   std::fclose( f );
   return n == sizeof( header ) && std::equal( header, header + 16, magic );
}

void copy_database( sqlite3* from, sqlite3* to, const std::string& context )
{
   sqlite3_backup* backup = sqlite3_backup_init( to, "main", from, "main" );
   if( backup == nullptr ) {
      fail( to, sqlite3_errcode( to ), context );
   }
   const int rc = sqlite3_backup_step( backup, -1 );
   sqlite3_backup_finish( backup );
   if( rc != SQLITE_DONE ) {
      fail( to, rc, context );
   }
}

}  // namespace benchlog::sqlite
