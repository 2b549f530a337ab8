// The rows of a merge: a log's experiment, enums, planner configurations, runs and
// progress samples, as the parser thread mapped them, bound to the INSERTs of the
// tables' current columns (spec/database.md, "Values" and "Merging").
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "benchlog/storage.hpp"
#include "messages.hpp"
#include "schema_evolution.hpp"

namespace benchlog::storage::detail {

// A statement run for every log, prepared once.
statement& prepared_once( backend& db, std::unique_ptr< statement >& s, const std::string& sql );

class row_writer {
public:
   explicit row_writer( backend& db );
   row_writer( const row_writer& ) = delete;
   row_writer& operator=( const row_writer& ) = delete;

   // A transaction starts: the schema and the planner rows are read again.
   void begin_transaction();

   // A log starts (in its savepoint or its transaction).
   void begin_log() noexcept { m_log_added_columns = false; }

   // The log was rolled back to its savepoint.
   void rolled_back_to_savepoint();

   // Statements prepared for columns of a log that did not commit (a column of
   // that name may come back with another type): prepared again when needed.
   void forget_statements();

   // Inserts the experiment row (adding its columns and enums); returns its id.
   std::int64_t experiment( const experiment_message& x );
   std::int64_t experiment_id() const noexcept { return m_experiment; }

   // The planner configuration (found or inserted) and the run columns that follow.
   void planner( const planner_message& p );
   void run_rows( const rows_message& rows, log_result& r );

   // The progress columns of the current planner and its samples.
   void progress_header( const progress_message& p );
   void progress_rows( const rows_message& rows, log_result& r );

private:
   // The INSERTs of one column set: one row, and many rows per execution (one
   // statement per batch keeps SQLite's per-statement work, such as the
   // AUTOINCREMENT bookkeeping in sqlite_sequence, off the per-row path).
   struct inserts {
      std::unique_ptr< statement > one;
      std::unique_ptr< statement > many;
      std::size_t batch = 1;
      int per_row = 0;
   };
   void ensure_columns( table t, const std::vector< column_spec >& columns );
   inserts& insert_statements( table t, const std::vector< column_spec >& columns );

   // The values of one row's cells, each distinct column once, from `out` on.
   void fill_cells( bound_value* out, const rows_message& rows, std::size_t begin, std::size_t width );

   backend& m_db;
   schema_columns m_schema;
   bool m_log_added_columns = false;
   std::vector< bool > m_integer_ok;   // per distinct column of the current planner or progress block
   std::map< std::string, inserts > m_inserts;
   std::map< std::string, std::unique_ptr< statement > > m_insert_experiment;   // by column list
   std::unique_ptr< statement > m_insert_enum;
   std::map< std::pair< std::string, std::string >, std::int64_t > m_planners;   // of this transaction
   std::int64_t m_experiment = 0;
   std::int64_t m_planner = 0;
   inserts* m_insert = nullptr;
   std::vector< int > m_keep;
   std::vector< std::int64_t > m_run_ids;
   std::vector< bound_value > m_values;
};

}  // namespace benchlog::storage::detail
