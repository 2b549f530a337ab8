// What `benchlog info` shows of any database, SQLite (migrate::database_summary) or
// PostgreSQL (postgres_summary): one struct, so that one printer serves both.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace benchlog::storage {

struct database_contents {
   struct column {
      std::string name;
      std::string declared_type;   // as the log declared it (REAL, INTEGER, BOOLEAN, ...)
      std::string stored_type;     // PostgreSQL's column type; empty for SQLite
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
   std::vector< experiment > experiments;
   std::vector< planner > planners;
   std::uint64_t runs = 0;
   std::uint64_t progress = 0;
   std::vector< column > experiment_properties;   // after the 12 fixed columns
   std::vector< column > run_properties;          // after id, experimentid, plannerid
   std::vector< column > progress_properties;     // after runid (and time)
};

}  // namespace benchlog::storage
