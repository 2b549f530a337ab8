// What `benchlog info` shows of a PostgreSQL database: postgres::summarize's result
// (benchlog/postgres.hpp), here so that it exists in builds without PostgreSQL too
// (storage::summarize_postgres, benchlog/postgres_tasks.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "benchlog/database_contents.hpp"

namespace benchlog::storage {

struct postgres_summary : database_contents {
   std::string server_version;
   std::string database;
   int layout = 0;   // 0: no benchlog tables
   std::uint64_t logs = 0;
};

}  // namespace benchlog::storage
