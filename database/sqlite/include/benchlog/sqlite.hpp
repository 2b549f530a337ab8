// The SQLite back end of the storage layer (benchlog/storage.hpp) and the
// database layout that `benchlog merge` writes (spec/database.md), for the tools
// that read, check or migrate such databases.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>

#include "benchlog/sqlite_connection.hpp"
#include "benchlog/storage.hpp"

struct sqlite3;

namespace benchlog::sqlite {

// PRAGMA user_version of the databases benchlog writes (spec/database.md, "Layout"):
//   0  not stamped: a database of ompl_benchmark_statistics (the five tables, no
//      benchlog_logs), or an empty file;
//   1  the five tables of ompl_benchmark_statistics exactly as it creates them,
//      plus benchlog_logs(hash TEXT PRIMARY KEY, file TEXT, merged_at TEXT,
//      experimentid INTEGER): one row per merged log, keyed by its SHA-256.
// A database with a larger number is refused (written by a newer benchlog).
inline constexpr int current_layout_version = 1;

// The user_version (0 for an empty or reference database).
int layout_version( sqlite3* db );
// True when the five tables of ompl_benchmark_statistics exist.
bool has_reference_tables( sqlite3* db );

// Creates what is missing of layout current_layout_version: the five tables in
// the reference's own DDL text and order (so sqlite_master matches), then
// benchlog_logs, and sets user_version. Runs inside the caller's transaction if
// one is open. Throws error, also for a layout newer than current_layout_version.
void create_schema( sqlite3* db );

// (Re)creates the views bestPlannerConfigsPerExperiment and bestPlannerConfigs
// with the reference's SQL: time + simplification_time when that column exists,
// time otherwise, total_time (its --moveit form) when runs has total_time but no time.
// Views that already have that SQL are left as they are (no schema change).
void create_views( sqlite3* db );

// The MySQL dump that `ompl_benchmark_statistics -m` writes for this database
// (benchlog_logs left out).
void write_mysql_dump( sqlite3* db, std::ostream& out );

// The storage back end over one connection (not thread-safe; one writer thread).
class backend : public storage::backend {
public:
   explicit backend( connection& c );
   ~backend() override;

   const char* name() const noexcept override { return "sqlite"; }
   sqlite3* handle() const noexcept { return m_db; }
   std::string placeholder( int index ) const override;
   void begin() override;
   void commit() override;
   void rollback() noexcept override;
   bool savepoints() const noexcept override { return true; }
   void savepoint() override;
   void release_savepoint() override;
   void rollback_to_savepoint() override;
   std::unique_ptr< storage::statement > prepare( const std::string& sql ) override;
   void execute( const std::string& sql ) override;
   void ensure_schema() override;
   std::vector< storage::column_info > table_columns( storage::table t ) override;
   void add_column( storage::table t, const std::string& column, const std::string& declared_type ) override;
   std::int64_t next_id( storage::table t ) override;
   void update_views() override;
   bool update_views_in_transaction() override;

private:
   sqlite3* m_db;
   bool m_in_transaction = false;
   std::map< storage::table, std::int64_t > m_next;   // ids handed out in this transaction
   std::map< storage::table, std::int64_t > m_next_at_savepoint;
};

}  // namespace benchlog::sqlite
