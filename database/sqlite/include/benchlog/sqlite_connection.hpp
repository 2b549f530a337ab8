// The one SQLite layer of benchlog: every reader and writer of a database file
// (merge, migrate, export, report, compare, the PostgreSQL export, Python, serve)
// opens it here, with one set of settings (spec/database.md, "Opening a database").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/storage.hpp"

struct sqlite3;
struct sqlite3_stmt;
struct sqlite3_value;

namespace benchlog::sqlite {

// Every SQLite failure: the message is SQLite's, with what benchlog was doing.
class error : public storage::database_error {
public:
   // Fatal unless the code says the log's data was refused (constraint, too big, SQL error).
   error( const std::string& message, int sqlite_code );
   int code() const noexcept { return m_code; }   // the primary result code (SQLITE_BUSY, ...)

private:
   int m_code;
};

// How long a connection waits for another connection's lock (merge, migrate,
// report, export alike): a concurrent `benchlog merge` holds it per batch.
inline constexpr int default_busy_timeout_ms = 120000;

// Size limits of an untrusted connection: a value (text or blob) or a row,
// and a statement's text. A hostile file cannot make a reader allocate more.
inline constexpr int untrusted_max_length = 256 * 1024 * 1024;
inline constexpr int untrusted_max_sql_length = 1000000;

struct open_options {
   bool create = true;              // create the file when it does not exist (not with read_only)
   bool read_only = false;
   // A file from elsewhere (export, report, compare, migrate's sources, an upload):
   // besides the settings of every connection, its views never run
   // (SQLITE_DBCONFIG_ENABLE_VIEW off: a query naming one fails), ATTACH is refused, values are
   // limited to untrusted_max_length, cells are checked (cell_size_check) and,
   // read-only, query_only is set.
   bool untrusted = false;
   bool foreign_keys = true;        // PRAGMA foreign_keys (migrate rebuilds tables without)
   int busy_timeout_ms = default_busy_timeout_ms;
};

// The options for reading a file nobody vouches for: read-only, untrusted.
inline open_options untrusted_read_only()
{
   open_options o;
   o.create = false;
   o.read_only = true;
   o.untrusted = true;
   return o;
}

// A connection with benchlog's settings, whatever the options: double-quoted
// strings off in DML and DDL (a misspelt identifier is an error, never a string),
// SQLITE_DBCONFIG_DEFENSIVE (no writes to the schema or to shadow tables),
// trusted_schema off (functions and virtual tables of a view or trigger must be
// innocuous), no trigger fires (SQLITE_DBCONFIG_ENABLE_TRIGGER off: the layout
// has none; foreign key actions still run), no extension loading, foreign keys on (unless not asked for), extended result codes, the busy timeout.
// Throws error when the file cannot be opened or (untrusted) its schema cannot be read.
class connection {
public:
   explicit connection( const std::string& path, const open_options& options = {} );
   ~connection();
   connection( connection&& other ) noexcept;
   connection& operator=( connection&& other ) noexcept;
   connection( const connection& ) = delete;
   connection& operator=( const connection& ) = delete;

   sqlite3* get() const noexcept { return m_db; }
   // Hands the handle over (the caller closes it with sqlite3_close_v2).
   sqlite3* release() noexcept
   {
      sqlite3* db = m_db;
      m_db = nullptr;
      return db;
   }
   // Runs SQL without results; throws error.
   void execute( const std::string& sql );

private:
   sqlite3* m_db = nullptr;
};

// A private database in a temporary file that SQLite deletes on close.
connection open_temporary( const open_options& options = {} );

// Throws error with the connection's message (or the code's) and what was being done.
[[noreturn]] void fail( sqlite3* db, int rc, std::string_view doing );
// Runs SQL without results; throws error naming its first line.
void exec( sqlite3* db, const std::string& sql );

// A prepared statement (text binds are copied).
class statement {
public:
   statement( sqlite3* db, std::string_view sql );
   ~statement();
   statement( const statement& ) = delete;
   statement& operator=( const statement& ) = delete;

   // True while there is a row; false when done. Throws error.
   bool step();
   void reset();

   statement& bind( int index, std::int64_t value );
   statement& bind( int index, int value ) { return bind( index, std::int64_t( value ) ); }
   statement& bind( int index, double value );
   statement& bind( int index, std::string_view value );
   statement& bind( int index, const char* value ) { return bind( index, std::string_view( value ) ); }
   statement& bind( int index, const std::string& value ) { return bind( index, std::string_view( value ) ); }
   statement& bind_null( int index );
   statement& bind_value( int index, const sqlite3_value* value );

   int columns() const noexcept;
   bool is_null( int index ) const noexcept;
   std::int64_t int64( int index ) const noexcept;
   double real( int index ) const noexcept;
   std::string text( int index ) const;
   // The text without a copy, valid until the next step, reset or column call.
   std::string_view text_view( int index ) const noexcept;
   sqlite3_value* value( int index ) const noexcept;
   sqlite3_stmt* get() const noexcept { return m_stmt; }

private:
   void check( int rc, const char* doing );
   sqlite3* m_db;
   sqlite3_stmt* m_stmt = nullptr;
};

std::int64_t query_int( sqlite3* db, const std::string& sql );
std::optional< std::string > query_text( sqlite3* db, const std::string& sql );

// BEGIN (IMMEDIATE by default) on construction; rolls back on destruction unless committed.
class transaction {
public:
   explicit transaction( sqlite3* db, bool immediate = true );
   ~transaction();
   transaction( const transaction& ) = delete;
   transaction& operator=( const transaction& ) = delete;
   void commit();

private:
   sqlite3* m_db;
   bool m_open = false;
};

// "name" with every " doubled (storage::quote_identifier).
std::string quote( std::string_view identifier );
// 'text' with every ' doubled, for the few places where SQL cannot bind (DDL defaults).
std::string quote_literal( std::string_view text );

struct table_column {
   std::string name;
   std::string type;   // as declared
   bool not_null = false;
   int pk = 0;
};

// Tables of a schema ("main", "src", ...), without SQLite's own, in creation order.
std::vector< std::string > table_names( sqlite3* db, const std::string& schema = "main" );
// ASCII case-insensitive, as SQLite compares names.
bool has_table( sqlite3* db, const std::string& table, const std::string& schema = "main" );
std::vector< table_column > table_columns( sqlite3* db, const std::string& table, const std::string& schema = "main" );
// The CREATE statement of a table, view, index or trigger.
std::optional< std::string > create_sql( sqlite3* db, const std::string& name, const std::string& schema = "main" );
int user_version( sqlite3* db, const std::string& schema = "main" );

// True when the file starts with SQLite's 16-byte header ("SQLite format 3\0").
bool is_sqlite_file( const std::string& path );

// Copies a whole database (the backup API) from one connection to another.
void copy_database( sqlite3* from, sqlite3* to, const std::string& context );

}  // namespace benchlog::sqlite
