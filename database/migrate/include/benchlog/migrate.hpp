// Schema migration and database-to-database merge (spec/database.md, "Layouts and
// migrations").
//
// Benchmark databases in the wild come in several layouts: the legacy MoveIt
// reader's one-table-per-planner layout, the OMPL reader's before 1.0 and 1.x, the
// layout of MoveIt's moveit_benchmark_statistics.py, the reference's current one
// and benchlog's own. migrate() upgrades any of them in place to benchlog's current
// layout, as numbered steps that each run in one transaction together with their
// record in the table benchlog_migrations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchlog/database_contents.hpp"

struct sqlite3;

namespace benchlog::migrate {

// The layouts migrate() recognises, from the oldest.
enum class layout {
   empty,              // no tables at all (a new or 0-byte file)
   moveit_legacy,      // MoveIt's legacy reader (2012-2016): known_planner_configs, one table per planner
   ompl_per_planner,   // OMPL's reader 0.9-0.14 (2010-2014): planner_configs, one table per planner
   ompl_pre_1_0,       // OMPL's reader of 2014 before 1.0: five tables, no version, no cpuinfo
   ompl_1_x,           // OMPL's reader 1.0-1.4.1: seed INTEGER
   moveit_script,      // MoveIt's moveit_benchmark_statistics.py: id ON CONFLICT REPLACE, seed INTEGER
   ompl_reference,     // OMPL's reader since 1.4.2 (ompl_benchmark_statistics): seed VARCHAR(24)
   benchlog,           // benchlog's current layout (PRAGMA user_version == current_version())
   benchlog_newer,     // written by a newer benchlog (user_version > current_version())
   unknown,
};

// Stable names used by the CLI and in spec/database.md: "moveit-legacy", "ompl-reference", ...
const char* to_string( layout l ) noexcept;
// One sentence: who writes the layout and when.
const char* describe( layout l ) noexcept;

// benchlog's current layout version: the PRAGMA user_version of its databases.
int current_version() noexcept;

struct detected_layout {
   layout kind = layout::unknown;
   int user_version = 0;
   bool partially_migrated = false;   // benchlog_migrations holds steps but the layout is not current
   std::vector< std::string > notes;  // what the detection saw (for `info` and for unknown layouts)
};

// Why a database cannot be migrated or merged.
class error : public std::runtime_error {
public:
   enum class kind {
      io,               // missing, unreadable, read-only, disk full, corrupt, or SQLite failed
      not_a_database,   // the file is not an SQLite database
      unknown_layout,   // an SQLite database, but not a benchmark database layout migrate knows
      newer_layout,     // written by a newer benchlog
   };

   error( kind k, const std::string& message )
      : std::runtime_error( message ),
        m_kind( k )
   {}

   [[nodiscard]] kind error_kind() const noexcept { return m_kind; }

private:
   kind m_kind;
};

// The CLI's exit code for an error (spec/database.md): 3 for io, 1 otherwise.
int exit_code( error::kind k ) noexcept;

// True when the file starts with the 16 bytes "SQLite format 3\0".
bool is_sqlite_file( const std::string& path );

// The migration steps, in the order they run. Numbers never change meaning.
struct step_description {
   int number;
   const char* name;
   const char* why;
};
const std::vector< step_description >& steps();

struct step_report {
   int number = 0;
   std::string name;
   std::vector< std::string > changes;   // one line per change, e.g. "runs.solved: 1080 text booleans -> 1/0"
};

struct options {
   bool keep_all_experiments = false;   // keep MoveIt's all_experiments pseudo-experiments

   // Test hooks (fault injection). before_step runs before a step's transaction
   // begins; before_commit runs after all of a step's statements, just before
   // COMMIT: an exception thrown there rolls the step back.
   std::function< void( int step ) > before_step;
   std::function< void( int step, sqlite3* db ) > before_commit;
   // Called once after the database is opened read-write (e.g. to set PRAGMA
   // max_page_count and simulate a full disk).
   std::function< void( sqlite3* db ) > on_open;
};

struct report {
   detected_layout before;
   std::vector< step_report > steps;   // applied (or, from check, that would be applied)
   std::vector< std::string > notes;   // what a step saw but left alone (e.g. an all_experiments that is not a copy)
   [[nodiscard]] bool changed() const noexcept { return !steps.empty(); }
};

detected_layout detect( sqlite3* db );
detected_layout detect_file( const std::string& path );

// Upgrades the database in place. Throws error; a failed step leaves the
// database as it was before that step (earlier steps stay committed).
report migrate( sqlite3* db, const options& opts = {} );
report migrate_file( const std::string& path, const options& opts = {} );

// What migrate_file would do, found by migrating a temporary copy. The file is
// only read.
report check_file( const std::string& path, const options& opts = {} );

// One row of benchlog_migrations.
struct applied_migration {
   int step = 0;
   std::string name;
   std::string applied_at;
   std::string summary;
};
std::vector< applied_migration > history( sqlite3* db );

// --- merging whole databases ------------------------------------------------

struct merge_options {
   bool keep_all_experiments = false;   // when migrating the copy of a source
   bool allow_duplicates = false;       // merge experiments the target already holds
};

struct merge_report {
   std::string source;
   report migration;                        // of the source's temporary copy
   std::size_t experiments = 0;             // added
   std::size_t duplicate_experiments = 0;   // skipped: the target already holds them
   std::size_t planners_added = 0;
   std::size_t planners_shared = 0;
   std::size_t enums_added = 0;
   std::size_t runs = 0;
   std::size_t progress = 0;
   std::vector< std::string > columns_added;   // "runs.\"foo\" REAL"
   std::vector< std::string > notes;
};

// Merges the database at source_path into target (which must be in the current
// layout), in one transaction. The source is only read: a copy of it is migrated
// in a temporary file first.
merge_report merge_database( sqlite3* target, const std::string& source_path, const merge_options& opts = {} );

// Opens (or creates) the target, migrates it in place if needed, and merges.
merge_report merge_database_file( const std::string& target_path, const std::string& source_path, const merge_options& opts = {} );

// --- describing a database (benchlog info) ----------------------------------

// The experiments, planners, counts and property columns (storage::database_contents,
// shared with PostgreSQL's summary), and what only an SQLite file has.
struct database_summary : storage::database_contents {
   detected_layout layout;
   std::vector< applied_migration > migrations;
   std::vector< std::string > enums;    // "status (10 values)"
   std::vector< std::string > tables;   // every table, for unknown layouts
   report plan;                         // what migrate would do
   std::string plan_error;              // when migrate could not run on the copy
};

// Reads the database (read-only) and, for a layout migrate can handle, what
// migrate would do.
database_summary summarize_file( const std::string& path, const options& opts = {} );

}  // namespace benchlog::migrate
