// Migrate's use of the one SQLite layer (benchlog/sqlite_connection.hpp): its
// statements, transactions and schema queries, plus what only migrate needs
// (opening with its file checks, its error kinds, the views and triggers it saves).
#pragma once

#include <sqlite3.h>

#include <string>
#include <vector>

#include "benchlog/migrate.hpp"
#include "benchlog/sqlite_connection.hpp"

namespace benchlog::migrate::detail {

using benchlog::sqlite::connection;
using benchlog::sqlite::create_sql;
using benchlog::sqlite::exec;
using benchlog::sqlite::has_table;
using benchlog::sqlite::query_int;
using benchlog::sqlite::query_text;
using benchlog::sqlite::quote;
using benchlog::sqlite::quote_literal;
using benchlog::sqlite::statement;
using benchlog::sqlite::table_columns;
using benchlog::sqlite::table_names;
using benchlog::sqlite::transaction;
using benchlog::sqlite::user_version;
using column_info = benchlog::sqlite::table_column;

// Called in a catch block: rethrows the current exception as migrate's error with
// prefix before its message and suffix after it. An error of the SQLite layer becomes not_a_database
// (SQLITE_NOTADB) or io; any other exception (a test hook's) leaves unchanged.
[[noreturn]] void rethrow( const std::string& prefix, const std::string& suffix = {} );

// Calls f(); what it throws leaves as migrate's error (rethrow), with prefix.
template< typename F >
auto guarded( const std::string& prefix, F&& f ) -> decltype( f() )
{
   try {
      return f();
   }
   catch( ... ) {
      rethrow( prefix );
   }
}

// The views (and their SQL) of main, in creation order.
struct schema_object {
   std::string name;
   std::string sql;
};
std::vector< schema_object > views( sqlite3* db );
std::vector< schema_object > triggers_and_indexes_of( sqlite3* db, const std::string& table );

enum class open_mode { read_only, read_write, create };

// Opens a file after checking that it is an SQLite database (or empty) and, for
// read_write, that it is writable. Throws error. read_only and `untrusted` (a
// scratch copy of a source) open with the untrusted settings: no trigger fires.
connection open_database( const std::string& path, open_mode mode, bool untrusted = false );

// A new private database in a temporary file that SQLite deletes on close.
connection open_temporary();

// Copies a whole database (the backup API) from one connection to another.
void copy_database( sqlite3* from, sqlite3* to, const std::string& context );

}  // namespace benchlog::migrate::detail
