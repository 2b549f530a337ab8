// What export, info, migrate and compare do with a PostgreSQL database, in every
// build: without PostgreSQL (-DBENCHLOG_POSTGRESQL=OFF) each function throws
// postgres_unavailable (the CLI: exit code 2). The front ends print the results.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "benchlog/backends.hpp"
#include "benchlog/postgres_summary.hpp"

namespace benchlog::storage {

// The benchlog layout version that this build creates in PostgreSQL (0 without it).
int postgres_current_layout() noexcept;

struct postgres_export_result {
   std::string database;   // the target for messages (no password)
   std::size_t experiments = 0;
   std::size_t planners = 0;
   std::uint64_t runs = 0;
   std::uint64_t progress = 0;
};

// The PostgreSQL database `target` (only its experiments named `experiment` unless
// empty) written into a new SQLite file at `path`, as postgres::export_to_sqlite.
// Throws postgres_unavailable, or database_error.
postgres_export_result export_postgres_to_sqlite( const std::string& target, const std::string& path, const std::string& experiment = {} );

// What `benchlog info` shows of a PostgreSQL database.
postgres_summary summarize_postgres( const std::string& target );

// benchlog migrate of a PostgreSQL database: creates the benchlog tables when they
// are missing (not with `check_only`). `before` newer than `current`: nothing done.
struct postgres_layout_change {
   std::string database;   // for messages
   int before = 0;
   int current = 0;
   bool created = false;
};

postgres_layout_change migrate_postgres( const std::string& target, bool check_only );

}  // namespace benchlog::storage
