// The PostgreSQL back end of the storage layer (benchlog/storage.hpp): many
// `benchlog merge` processes, on many machines, merging into one server at once;
// and the export of such a database to the SQLite file Planner Arena reads
// (spec/database.md, "PostgreSQL").
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/postgres_summary.hpp"
#include "benchlog/storage.hpp"

struct pg_conn;

namespace benchlog::postgres {

// The layout benchlog writes into PostgreSQL, kept in benchlog_meta ('layout'):
//   1  the five tables of ompl_benchmark_statistics with the same columns in the
//      same order (types mapped, spec/database.md), benchlog_logs, and
//      benchlog_planner_uses (the planner configurations of each log in order,
//      so that an export numbers them as one SQLite merge would).
// A database with a larger number is refused (written by a newer benchlog).
inline constexpr int current_layout_version = 1;

// Every PostgreSQL failure. Not fatal when the server refused the data of the log
// being merged (a value its column's type cannot hold, a constraint): that log is
// rejected, the others still merge. Fatal otherwise (connection, server, permissions).
class error : public storage::database_error {
public:
   error( const std::string& message, bool fatal, std::string sqlstate = {} );
   const std::string& sqlstate() const noexcept { return m_sqlstate; }   // "" when not from the server

private:
   std::string m_sqlstate;
};

// True for the database arguments that name a PostgreSQL database:
// "postgresql://..." and "postgres://..." (libpq connection URIs), and "pg:" followed
// by nothing (the PG* environment variables alone) or by "key=value ..." settings.
bool is_target( std::string_view database ) noexcept;

// What is to be passed to libpq for such an argument ("pg:" taken off).
std::string conninfo( std::string_view database );

// One connection with benchlog's settings: client encoding = the server's (bytes
// pass unchanged), shortest exact float output, notices off.
class connection {
public:
   // Throws error (fatal) with libpq's message when the server cannot be reached.
   explicit connection( const std::string& database );
   ~connection();
   connection( const connection& ) = delete;
   connection& operator=( const connection& ) = delete;

   pg_conn* get() const noexcept { return m_conn; }
   // The database for messages: user@host:port/dbname, never the password.
   const std::string& display() const noexcept { return m_display; }
   // Runs SQL without parameters or results; throws error.
   void execute( const std::string& sql );
   // Re-establishes a broken connection (after a server restart). True when it is up.
   bool reconnect();
   bool broken() const noexcept;

private:
   void configure();
   std::string m_conninfo;
   pg_conn* m_conn = nullptr;
   std::string m_display;
};

// The benchlog_meta layout number; 0 when the database has no benchlog tables.
int layout_version( connection& c );

// Creates what is missing of layout current_layout_version, in its own transaction
// under an advisory lock (many processes may start at once). Throws error, also
// for a layout newer than current_layout_version.
void create_schema( connection& c );

// A column of a table as the merge sees it: its SQLite name and declared type
// (kept in the column's comment), and its PostgreSQL name and type.
struct column {
   std::string name;            // as in SQLite
   std::string declared_type;   // as SQLite would declare it ("BOOLEAN", "VARCHAR(128)", "")
   std::string pg_name;         // differs from name only when name does not fit PostgreSQL (64+ bytes)
   std::string pg_type;         // "bigint", "double precision" or "text"
};

// The PostgreSQL type that holds the values SQLite would store in a column of this
// declared type (spec/database.md, "PostgreSQL", "Types").
std::string pg_type_of( std::string_view declared_type );

// The columns of a table in their order.
std::vector< column > table_columns( connection& c, storage::table t );

// The storage back end over one connection (one writer thread).
//
// A log's rows are collected on the client and sent in one short transaction at
// its end (COPY for runs and progress), so that schema changes, which PostgreSQL
// makes under an exclusive table lock, never wait on a writer in the middle of a
// log: add_column() commits at once, under an advisory lock, and re-reads the
// columns first; find_or_insert() of a planner configuration reserves its id at
// once and inserts it with the log (ON CONFLICT with a unique index: a concurrent
// writer's equal configuration wins and the log's rows are pointed at it).
class backend : public storage::backend {
public:
   explicit backend( connection& c );
   ~backend() override;

   const char* name() const noexcept override { return "postgresql"; }
   std::string placeholder( int index ) const override;
   void begin() override;
   void commit() override;
   void rollback() noexcept override;
   std::unique_ptr< storage::statement > prepare( const std::string& sql ) override;
   void execute( const std::string& sql ) override;
   void ensure_schema() override;
   std::vector< storage::column_info > table_columns( storage::table t ) override;
   void add_column( storage::table t, const std::string& column, const std::string& declared_type ) override;
   std::int64_t next_id( storage::table t ) override;
   std::int64_t find_or_insert( storage::table t, const std::vector< std::string >& key_columns, const std::vector< std::string >& key ) override;
   void update_views() override;

   struct state;   // implementation (src/backend.cpp)

private:
   std::unique_ptr< state > m;
};

// ---------------------------------------------------------------------------
// Export to SQLite.

struct export_options {
   std::string experiment;   // only the experiments of this name ("" = all)
};

struct export_summary {
   std::size_t experiments = 0;
   std::size_t planners = 0;
   std::uint64_t runs = 0;
   std::uint64_t progress = 0;
};

// Writes the database that `benchlog merge` builds from the same logs merged in the
// order of their experiment ids (the order their merges began) into a new SQLite
// file at `path`: built beside it and renamed over it only when complete. Ids are
// numbered again from 1 as one SQLite merge numbers them. Throws error (PostgreSQL)
// or storage::database_error (SQLite).
export_summary export_to_sqlite( connection& from, const std::string& path, const export_options& options = {} );

// ---------------------------------------------------------------------------
// What `benchlog info` shows.

using database_summary = storage::postgres_summary;

database_summary summarize( connection& c );

}  // namespace benchlog::postgres
