// The reference layout: the tables and fixed columns that ompl_benchmark_statistics
// creates (its DDL byte for byte), how property names become column names and back,
// and the text of experiments.version. One definition for the validator, the log
// writer, the converters and the database layers (spec/database.md).
#pragma once

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/columns.hpp"   // run_column_name, experiment_column_name
#include "benchlog/value.hpp"

namespace benchlog::reference_schema {

// A fixed column: its name, the type the reference declares, and what its values are.
struct column {
   const char* name;
   const char* declared_type;
   value_kind kind;
};

// A table of the reference and its fixed columns in order (properties follow them).
struct table {
   const char* name;
   const column* first;
   std::size_t count;

   constexpr const column* begin() const noexcept { return first; }
   constexpr const column* end() const noexcept { return first + count; }
   constexpr std::size_t size() const noexcept { return count; }
   constexpr const column& operator[]( std::size_t i ) const noexcept { return first[ i ]; }
};

// The 12 columns every experiments table starts with; the benchmark parameters follow.
inline constexpr column experiment_columns[] = {
   { "id", "INTEGER", value_kind::integer },         { "name", "VARCHAR(512)", value_kind::text },
   { "totaltime", "REAL", value_kind::real },         { "timelimit", "REAL", value_kind::real },
   { "memorylimit", "REAL", value_kind::real },       { "runcount", "INTEGER", value_kind::integer },
   { "version", "VARCHAR(128)", value_kind::text },   { "hostname", "VARCHAR(1024)", value_kind::text },
   { "cpuinfo", "TEXT", value_kind::text },           { "date", "DATETIME", value_kind::text },
   { "seed", "VARCHAR(24)", value_kind::text },       { "setup", "TEXT", value_kind::text },
};
inline constexpr column planner_config_columns[] = {
   { "id", "INTEGER", value_kind::integer },
   { "name", "VARCHAR(512)", value_kind::text },
   { "settings", "TEXT", value_kind::text },
};
inline constexpr column enum_columns[] = {
   { "name", "VARCHAR(512)", value_kind::text },
   { "value", "INTEGER", value_kind::integer },
   { "description", "TEXT", value_kind::text },
};
inline constexpr column run_columns[] = {
   { "id", "INTEGER", value_kind::integer },
   { "experimentid", "INTEGER", value_kind::integer },
   { "plannerid", "INTEGER", value_kind::integer },
};
// "time" is also the first progress property of a log.
inline constexpr column progress_columns[] = {
   { "runid", "INTEGER", value_kind::integer },
   { "time", "REAL", value_kind::real },
};

inline constexpr table experiments{ "experiments", experiment_columns, std::size( experiment_columns ) };
inline constexpr table planner_configs{ "plannerConfigs", planner_config_columns, std::size( planner_config_columns ) };
inline constexpr table enums{ "enums", enum_columns, std::size( enum_columns ) };
inline constexpr table runs{ "runs", run_columns, std::size( run_columns ) };
inline constexpr table progress{ "progress", progress_columns, std::size( progress_columns ) };

// The five tables in the order the reference creates them.
inline constexpr table tables[] = { experiments, planner_configs, enums, runs, progress };

// The names of a table's fixed columns from the `from`-th on.
std::vector< const char* > column_names( const table& t, std::size_t from = 0 );

// ompl_benchmark_statistics' own DDL of the five tables, byte for byte: SQLite keeps
// the text in sqlite_master, and tools compare it (tests/database: it declares
// exactly the columns above).
inline constexpr const char* ddl =
   "CREATE TABLE IF NOT EXISTS experiments\n"
   "        (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),\n"
   "        totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,\n"
   "        version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,\n"
   "        date DATETIME, seed VARCHAR(24), setup TEXT);\n"
   "        CREATE TABLE IF NOT EXISTS plannerConfigs\n"
   "        (id INTEGER PRIMARY KEY AUTOINCREMENT,\n"
   "        name VARCHAR(512) NOT NULL, settings TEXT);\n"
   "        CREATE TABLE IF NOT EXISTS enums\n"
   "        (name VARCHAR(512), value INTEGER, description TEXT,\n"
   "        PRIMARY KEY (name, value));\n"
   "        CREATE TABLE IF NOT EXISTS runs\n"
   "        (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,\n"
   "        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,\n"
   "        FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);\n"
   "        CREATE TABLE IF NOT EXISTS progress\n"
   "        (runid INTEGER, time REAL, PRIMARY KEY (runid, time),\n"
   "        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE)";

// Property names to column names: run_column_name (runs and progress: words joined
// by '_') and experiment_column_name (words run together, '-' -> '_'), columns.hpp.
// The inverse for runs and progress: "solution_length" -> "solution length" (both
// spellings give the same column; OMPL writes words); a column with a leading,
// trailing or doubled '_' is its own name. An experiment column has no inverse
// (words run together cannot be split): it is used as it is.
std::string run_property_name( std::string_view column );

// experiments.version is "<library> <version>": the first word of the library line
// and the last word of the version line, as the reference reads them; no_version
// for a log without a version line.
inline constexpr char no_version[] = "OMPL 0.0.0";
std::string version_text( std::string_view library, std::string_view version );

// The inverse, as a log is written back from a database: split at the last space;
// "version" as the version is the reference's reading of an empty version ("").
struct version_parts {
   std::string library;
   std::string version;
};
version_parts parse_version_text( std::string_view text );

}  // namespace benchlog::reference_schema
