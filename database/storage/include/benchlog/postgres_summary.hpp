// What `benchlog info` shows of a PostgreSQL database: postgres::summarize's result
// (benchlog/postgres.hpp), here so that it exists in builds without PostgreSQL too
// (storage::summarize_postgres, benchlog/postgres_tasks.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace benchlog::storage {

struct postgres_summary {
   struct column {
      std::string name;
      std::string declared_type;
      std::string pg_type;
   };
   struct experiment {
      std::int64_t id = 0;
      std::string name;
      std::string version;
      std::string date;
      std::uint64_t runs = 0;
   };
   struct planner {
      std::int64_t id = 0;
      std::string name;
      std::uint64_t runs = 0;
   };
   std::string server_version;
   std::string database;
   int layout = 0;   // 0: no benchlog tables
   std::vector< experiment > experiments;
   std::vector< planner > planners;
   std::uint64_t runs = 0;
   std::uint64_t progress = 0;
   std::uint64_t logs = 0;
   std::vector< column > experiment_properties;   // after the 12 fixed columns
   std::vector< column > run_properties;          // after id, experimentid, plannerid
   std::vector< column > progress_properties;     // after runid
};

}  // namespace benchlog::storage
