// Small RAII helpers over the SQLite C API for the migration code.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/migrate.hpp"
#include "benchlog/sqlite_connection.hpp"

namespace benchlog::migrate::detail {

// "name" with every " doubled: the only identifier quoting used.
std::string quote( std::string_view identifier );
// 'text' with every ' doubled, for the few places where SQL cannot bind (DDL defaults).
std::string quote_literal( std::string_view text );

// Throws error (kind from the SQLite result code) with the connection's message.
[[noreturn]] void fail( sqlite3* db, int rc, const std::string& context );

class statement {
public:
   statement( sqlite3* db, const std::string& sql );
   ~statement();
   statement( const statement& ) = delete;
   statement& operator=( const statement& ) = delete;

   // True while there is a row; false when done.
   bool step();
   void reset();

   statement& bind( int index, std::int64_t value );
   statement& bind( int index, double value );
   statement& bind( int index, std::string_view value );
   statement& bind_null( int index );
   statement& bind_value( int index, const sqlite3_value* value );

   int columns() const noexcept;
   bool is_null( int index ) const noexcept;
   std::int64_t int64( int index ) const noexcept;
   double real( int index ) const noexcept;
   std::string text( int index ) const;
   sqlite3_value* value( int index ) const noexcept;
   sqlite3_stmt* get() const noexcept { return m_stmt; }

private:
   sqlite3* m_db;
   sqlite3_stmt* m_stmt = nullptr;
   std::string m_sql;
};

void exec( sqlite3* db, const std::string& sql );
std::int64_t query_int( sqlite3* db, const std::string& sql );
std::optional< std::string > query_text( sqlite3* db, const std::string& sql );

struct column_info {
   std::string name;
   std::string type;   // as declared
   bool not_null = false;
   int pk = 0;
};

// Tables of a schema ("main", "src", ...), without SQLite's own, in creation order.
std::vector< std::string > table_names( sqlite3* db, const std::string& schema = "main" );
bool has_table( sqlite3* db, const std::string& table, const std::string& schema = "main" );
std::vector< column_info > table_info( sqlite3* db, const std::string& table, const std::string& schema = "main" );
std::optional< std::string > create_sql( sqlite3* db, const std::string& name, const std::string& schema = "main" );
int user_version( sqlite3* db, const std::string& schema = "main" );

// The views (and their SQL) of main, in creation order.
struct schema_object {
   std::string name;
   std::string sql;
};
std::vector< schema_object > views( sqlite3* db );
std::vector< schema_object > triggers_and_indexes_of( sqlite3* db, const std::string& table );

// The connection of the one SQLite layer (benchlog/sqlite_connection.hpp).
using connection = benchlog::sqlite::connection;

enum class open_mode { read_only, read_write, create };

// Opens a file after checking that it is an SQLite database (or empty) and, for
// read_write, that it is writable. Throws error. read_only and `untrusted` (a
// scratch copy of a source) open with the untrusted settings: no trigger fires.
connection open_database( const std::string& path, open_mode mode, bool untrusted = false );

// A new private database in a temporary file that SQLite deletes on close.
connection open_temporary();

// Copies a whole database (the backup API) from one connection to another.
void copy_database( sqlite3* from, sqlite3* to, const std::string& context );

// Rolls back on destruction unless committed.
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

}  // namespace benchlog::migrate::detail
