// Reads an OMPL benchmark database (the schema of ompl_benchmark_statistics) into
// the columns the report needs. Read-only; tolerant of what real databases hold:
// NULLs, text in numeric columns ('true'/'false', '-nan'), missing tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace benchlog::report::detail {

enum class attribute_kind {
   numeric,       // box plots
   boolean,       // bars of % true
   enumeration,   // stacked bars with the descriptions of the enums table
   text,          // not plotted (robowflex host names, planner ids, ...)
   empty,         // no value in any run
};

struct run_attribute {
   std::string column;
   std::string declared_type;
   attribute_kind kind = attribute_kind::numeric;
   std::vector< double > values;  // one per run; NaN = missing (NULL, text, non-finite)
   std::size_t null_values = 0;
   std::size_t text_values = 0;       // text that is neither a number nor true/false
   std::size_t word_booleans = 0;     // 'true'/'false' text (MoveIt 2) read as 1/0
   std::size_t nonfinite_values = 0;  // nan, inf, and the DBL_MAX stand-in
   // Counted over every run, kept or not (load_options), for the kind.
   std::size_t numbers = 0;
   bool zero_one = true;
   bool values_kept = true;           // false: `values` is empty (load_options::values)
};

struct experiment_info {
   std::int64_t id = 0;
   std::string name;
   std::string version;
   double time_limit = 0;    // NaN if unknown
   double memory_limit = 0;  // NaN if unknown
   // Every column of the row, aligned with database::experiment_columns; nullopt = NULL.
   std::vector< std::optional< std::string > > cells;
};

// Planners are grouped by label (the name without geometric_/control_), as in
// Planner Arena; a label may cover several plannerConfigs rows.
struct planner_info {
   std::string label;
   std::vector< std::int64_t > config_ids;
   std::vector< std::string > settings;  // distinct settings texts
   std::size_t colour = 0;               // index into the palette, fixed per database
   std::size_t runs = 0;
};

struct enum_value {
   std::int64_t value = 0;
   std::string description;
};

class database;

// What a reader needs (compare: the runs of its two samples, a few attributes, no
// progress). The experiments, planners, enums and every attribute's kind and counts
// are read whole either way, so that they do not depend on the selection.
struct load_options {
   bool progress = true;   // the progress summary (progress_rows, progress_max_time)
   // Called once the experiments are read: keep the runs of experiment e if
   // result[ e ] (an empty result keeps every run).
   std::function< std::vector< bool >( const database& ) > experiments;
   // Keep the values of this run column (null: every column).
   std::function< bool( const std::string& column ) > values;
};

class database {
public:
   // Throws report_error (io: missing or unreadable; invalid: not a benchmark database).
   explicit database( const std::string& path, const load_options& options = {} );
   ~database();
   database( const database& ) = delete;
   database& operator=( const database& ) = delete;

   std::string path;
   std::vector< std::string > experiment_columns;
   std::vector< std::string > parameter_columns;  // experiment columns after the 12 fixed ones
   std::vector< experiment_info > experiments;
   std::vector< planner_info > planners;

   // Runs (those load_options kept), column-wise.
   std::vector< std::int64_t > run_ids;
   std::vector< std::size_t > run_experiment;  // index into experiments
   std::vector< std::size_t > run_planner;     // index into planners
   std::vector< run_attribute > attributes;
   std::size_t orphan_runs = 0;  // runs whose experiment or planner row is missing (skipped)

   std::optional< std::size_t > solved_attribute;  // `solved`, or robowflex's `success`
   std::optional< std::size_t > time_attribute;    // `time`, or legacy MoveIt's `total_time`

   bool has_enums_table = false;
   std::map< std::string, std::vector< enum_value > > enums;

   bool has_progress_table = false;
   std::vector< std::string > progress_columns;  // after runid and time
   std::size_t progress_rows = 0;
   // Largest progress time per experiment index (absent: no progress rows).
   std::map< std::size_t, double > progress_max_time;

   // Calls f( run index, time, values ) for every progress row with a usable time,
   // ordered by run then time; values has one entry per progress column, NaN = missing.
   void for_each_progress_row( const std::function< void( std::size_t, double, const std::vector< double >& ) >& f ) const;

   // Typical time between two progress samples of a run (OMPL samples at a fixed
   // period, 0.05 s by default), estimated from the first rows; NaN if unknown.
   [[nodiscard]] double progress_sample_period() const;

   [[nodiscard]] const run_attribute* find_attribute( const std::string& column ) const;

private:
   void read_tables();
   void read_experiments();
   void read_planners();
   void read_enums();
   void read_runs( const load_options& options );
   void read_progress_summary();
   void classify_attributes();

   sqlite3* m_db = nullptr;
   std::map< std::string, std::vector< std::pair< std::string, std::string > > > m_tables;  // name -> (column, type)
   // Run index of a run id: run_ids is in id order (ORDER BY id), so a binary search,
   // or a cursor moving forward for rows in runid order; the map only when the ids are
   // not ascending integers (a damaged database).
   [[nodiscard]] std::optional< std::size_t > run_index( std::int64_t id, std::size_t& cursor ) const;
   bool m_ids_sorted = true;
   std::map< std::int64_t, std::size_t > m_run_index;
   // Runs whose experiment exists but whose planner does not (skipped, counted in
   // orphan_runs): their progress still counts for progress_max_time. Sorted by id.
   std::vector< std::pair< std::int64_t, std::size_t > > m_orphan_experiment_runs;
};

}  // namespace benchlog::report::detail
