// Shared by the migration steps, the runner, the merge and the summary.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "benchlog/migrate.hpp"
#include "benchlog/reference_schema.hpp"
#include "sqlite_util.hpp"

namespace benchlog::migrate::detail {

// The column lists of the current layout, read from the DDL of benchlog::sqlite
// (create_schema on a scratch database), so that no second copy of it exists.
struct current_columns {
   std::vector< column_info > experiments;   // the 12 fixed columns
   std::vector< column_info > runs;          // id, experimentid, plannerid
   std::vector< column_info > progress;      // runid, time
};
const current_columns& current();

bool iequals( std::string_view a, std::string_view b ) noexcept;
std::string upper( std::string_view s );
bool contains_column( const std::vector< column_info >& columns, std::string_view name ) noexcept;

// benchlog::sqlite's create_schema, with the user_version put back as it was:
// only the last step stamps the layout.
void create_current_tables( sqlite3* db );

inline constexpr const char* migrations_table = "benchlog_migrations";
inline constexpr const char* logs_table = "benchlog_logs";
inline constexpr const char* all_experiments_name = "all_experiments";
inline constexpr const char* no_version = reference_schema::no_version;   // what the reference stores for a log without a version line

// The catalogue entry and body of one step. A step returns the changes it made
// (empty: nothing to do, the runner rolls back and records nothing) and may add
// notes that are not changes (kept pseudo-experiments, values left as they are).
struct step_context {
   sqlite3* db;
   const options& opts;
   std::vector< std::string >& notes;
};
using step_function = std::vector< std::string > ( * )( step_context& ctx );

struct step_definition {
   step_description description;
   step_function apply;
   bool checks_foreign_keys;   // rebuilds or deletes rows: PRAGMA foreign_key_check before commit
};
const std::vector< step_definition >& step_definitions();

// SQL functions benchlog_repair(value, kind) and benchlog_repair_kind(value, kind)
// used by the value step (kind = int(benchlog::value_kind)).
void register_functions( sqlite3* db );

// Saves, drops and recreates views (a view that names a missing table or column
// makes ALTER TABLE RENAME fail, and the 12-step rebuild recreates them).
std::vector< schema_object > drop_views( sqlite3* db );
// Recreates the views; with verify, a view that no longer compiles is dropped and
// reported in notes. The reference's two views are skipped (benchlog::sqlite::create_views).
void restore_views( sqlite3* db, const std::vector< schema_object >& saved, bool verify, std::vector< std::string >& notes );

std::int64_t sequence_of( sqlite3* db, const std::string& table );
void set_sequence_at_least( sqlite3* db, const std::string& table, std::int64_t seq );

}  // namespace benchlog::migrate::detail
