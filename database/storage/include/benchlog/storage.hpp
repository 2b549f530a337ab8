// The storage layer: ONE writer that merges benchmark logs into the database of
// ompl_benchmark_statistics (spec/database.md), over a small back-end interface.
//
// The writer (merge_logs) owns every rule: schema evolution, planner-config
// dedup by (name, settings), enums, id assignment, value mapping and the
// deliberate fixes. A back end only runs SQL. To add a back end (PostgreSQL),
// implement `backend` and `statement`; nothing of the logic is to be copied.
//
// What the writer expects of a back end:
//  - begin()/commit()/rollback(): one write transaction per log, or per batch of
//    logs when the back end has savepoints() (each log then in a savepoint of
//    its own, rolled back alone when it is rejected). begin() must make the
//    transaction the only writer of the rows it reads back (SQLite: BEGIN
//    IMMEDIATE with a busy timeout; a back end with concurrent writers takes the
//    locks it needs, see find_or_insert() and add_column()).
//  - prepare(sql): the writer's SQL uses only what SQLite and PostgreSQL share:
//    identifiers quoted with quote_identifier(), parameters written as
//    placeholder(i), `INSERT ... ON CONFLICT DO NOTHING`, multi-row
//    `VALUES (...), (...)` (at most 64 rows, 2000 parameters), no RETURNING.
//  - Values are bound, never spliced. Numbers of a log are bound as text, so
//    that the column's type converts them as the reference's inserts do
//    (SQLite: column affinity; PostgreSQL: the type's input function); only
//    booleans fixed to 0/1, ids, and integers in canonical form ("0", "-12")
//    for columns whose declared type has an affinity are bound as integers
//    (the same stored value, without the conversion). Rows go through
//    statement::bind_values(), one call per row or batch.
//  - Ids are explicit: the writer asks next_id() for every new row and inserts
//    the id itself, so a back end may hand out ids in batches (sequences).
//  - Statements stay valid until the back end is destroyed; the writer caches them
//    across transactions.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/diagnostic.hpp"
#include "benchlog/error.hpp"
#include "benchlog/model.hpp"

namespace benchlog::storage {

// A failure of the database itself (I/O, corruption, lock timeout): the merge
// stops, the log in flight is rolled back (kind io: exit code 3).
// A failure that is not fatal (fatal() false) concerns the log being merged only
// (a constraint, a value too big, too many columns): that log is rejected, the
// others still merge.
class database_error : public benchlog::error {
public:
   explicit database_error( const std::string& message, bool fatal = true, kind k = kind::io ) : error( k, message ), m_fatal( fatal ) {}
   bool fatal() const noexcept { return m_fatal; }

private:
   bool m_fatal;
};

// The tables of the layout (spec/database.md).
enum class table { experiments, planner_configs, enums, runs, progress, logs };

// "experiments", "plannerConfigs", "enums", "runs", "progress", "benchlog_logs".
const char* table_name( table t ) noexcept;

// "name" with every '"' doubled: a valid quoted identifier in SQLite and PostgreSQL.
std::string quote_identifier( std::string_view name );

struct column_info {
   std::string name;
   std::string declared_type;   // as the back end reports it (SQLite: PRAGMA table_info's type)
};

// A value for statement::bind_values(); text is not copied.
struct bound_value {
   enum class kind : std::uint8_t { null, integer, real, text };
   kind k = kind::null;
   std::int64_t i = 0;
   double r = 0.0;
   std::string_view s;
};

// A prepared statement. Parameters are numbered from 1, result columns from 0.
class statement {
public:
   virtual ~statement() = default;
   // Binds values[0], values[1], ... to parameters first, first + 1, ...: the writer
   // binds a row (or a batch of rows) with one call. The default calls bind_* for each.
   virtual void bind_values( int first, const bound_value* values, std::size_t count );
   // Text is not copied: it must stay valid until step() returns.
   virtual void bind_null( int index ) = 0;
   virtual void bind_int( int index, std::int64_t value ) = 0;
   virtual void bind_double( int index, double value ) = 0;
   virtual void bind_text( int index, std::string_view value ) = 0;
   // Runs the statement: true while a result row is available.
   virtual bool step() = 0;
   // Rows the last step() inserted (0 after ON CONFLICT DO NOTHING skipped one).
   virtual std::int64_t affected_rows() = 0;
   // Ready for the next execution. Bindings are not kept: bind every parameter again.
   virtual void reset() = 0;
   virtual bool column_is_null( int index ) = 0;
   virtual std::int64_t column_int( int index ) = 0;
   virtual std::string column_text( int index ) = 0;
};

class backend {
public:
   virtual ~backend() = default;

   // For messages: "sqlite", "postgresql".
   virtual const char* name() const noexcept = 0;
   // The text of parameter i (1-based) in SQL: "?" (SQLite), "$1" (PostgreSQL).
   // The writer's parameters appear in its SQL in the order of their numbers.
   virtual std::string placeholder( int index ) const = 0;

   virtual void begin() = 0;
   virtual void commit() = 0;
   virtual void rollback() noexcept = 0;

   // Savepoints inside the open transaction, so that logs share a transaction (and
   // its syncs) while each stays all or nothing. False (the default): the writer
   // gives every log a transaction of its own and never calls the other three.
   virtual bool savepoints() const noexcept { return false; }
   virtual void savepoint() {}
   virtual void release_savepoint() {}
   // Undoes everything since savepoint(), the ids it handed out included, and
   // ends the savepoint; the transaction stays open.
   virtual void rollback_to_savepoint() {}

   virtual std::unique_ptr< statement > prepare( const std::string& sql ) = 0;
   virtual void execute( const std::string& sql ) = 0;

   // Inside a transaction: creates the tables that are missing and stamps the
   // layout version; throws database_error for a layout newer than this build.
   virtual void ensure_schema() = 0;
   // The columns of a table in their order.
   virtual std::vector< column_info > table_columns( table t ) = 0;
   // Adds a column; `declared_type` is one of storage::safe_type()'s results
   // (SQLite declares it as is; another back end maps it, spec/database.md).
   // A back end with concurrent writers serializes schema changes here
   // (PostgreSQL: an advisory lock, then re-read the columns).
   virtual void add_column( table t, const std::string& column, const std::string& declared_type ) = 0;
   // The id of the next new row of experiments, plannerConfigs or runs. Ids of one
   // transaction increase; they need not be consecutive.
   virtual std::int64_t next_id( table t ) = 0;
   // The id of the row whose key columns equal `key` (text values), inserting it with
   // next_id() when absent. The default SELECTs then INSERTs, which is right when
   // begin() holds the write lock; a back end with concurrent writers overrides it.
   virtual std::int64_t find_or_insert( table t, const std::vector< std::string >& key_columns, const std::vector< std::string >& key );
   // Recreates the reference's views (bestPlannerConfigsPerExperiment,
   // bestPlannerConfigs) from the current runs columns, in its own transaction.
   virtual void update_views() = 0;
   // The same inside the log's open transaction, so that the views change together
   // with the run columns they read (a failure then leaves neither). False when the
   // back end cannot: the writer then calls update_views() after the merge.
   virtual bool update_views_in_transaction() { return false; }
};

// The declared type of a new column for a property type word of a log
// (spec/database.md, "Declared types"): a whitelisted word (BOOLEAN INTEGER REAL
// ENUM DOUBLE STRING TEXT INT BIGINT VARCHAR(n), any case) is kept as written;
// anything else becomes the name of the type affinity that SQLite would have given
// the word (INTEGER, TEXT, REAL, NUMERIC, or "" for none), so values are stored
// as the reference stores them but no text of the log reaches the schema.
std::string safe_type( std::string_view type_word );

// ---------------------------------------------------------------------------
// Merging.

struct merge_options {
   bool allow_duplicates = false;   // merge a log whose content hash is already recorded
   unsigned jobs = 0;               // parser threads; 0 = one per core besides the writer's (at least 1)
   bool views = true;               // recreate the views after merging (the reference always does)
   std::size_t queue_bytes = 4u << 20;   // per log: how far a parser may run ahead of the writer
   // With a back end that has savepoints: a transaction commits after this many
   // logs or once it is `commit_interval_ms` old, whichever comes first, at a log's
   // end (1: a transaction per log). What a crash loses is what is not committed.
   std::size_t commit_every = 256;
   unsigned commit_interval_ms = 1000;
   // Set (by a signal handler, another thread or the progress callback) to stop the
   // merge: the log being written is rolled back and reported not_merged like the
   // rest, the logs merged whole before it are committed (merge_summary::interrupted).
   const std::atomic< bool >* stop = nullptr;
};

enum class log_outcome {
   merged,
   duplicate,   // already in the database (same SHA-256), nothing added
   rejected,    // invalid or unreadable: nothing added
   not_merged,  // the merge stopped (database failure) before this log
};

struct log_result {
   std::string file;                   // as given; "<stdin>" for "-"
   log_outcome outcome = log_outcome::rejected;
   std::string sha256;                 // hex; empty when unreadable
   std::int64_t experiment_id = 0;     // merged: its experiments.id
   std::uint64_t runs = 0;             // run rows added
   std::uint64_t progress_rows = 0;    // progress rows added
   std::uint64_t progress_duplicates = 0;   // (runid, time) seen twice: dropped like the reference
   // The first error (why the log was rejected), then the warnings about values
   // stored differently from the log's text (W408 comma decimals).
   std::vector< diagnostic > diagnostics;
   std::size_t warnings = 0;           // all the validator's warnings
   const diagnostic* first_error() const noexcept;
};

struct merge_summary {
   std::vector< log_result > logs;     // in the order given
   std::size_t merged = 0;
   std::size_t duplicates = 0;
   std::size_t rejected = 0;
   std::uint64_t runs = 0;
   bool database_failed = false;       // a database_error stopped the merge
   std::string database_error;         // its message
   bool interrupted = false;           // merge_options::stop stopped it
};

// Called by the writer thread after each log and every few thousand rows: the
// index of the log, bytes of it written, its size (0 when unknown).
using progress_callback = std::function< void( std::size_t log, std::uint64_t done, std::uint64_t size ) >;

// Merges the logs ("-" = standard input) into the back end's database, each whole
// or not at all (a transaction, or a savepoint in a transaction of a batch of
// logs: merge_options::commit_every), in the order given (ids follow that order)
// while parsing runs on other threads. Never throws for a bad log; a database
// failure stops the merge and is reported in the summary: the open transaction
// is rolled back, and the logs it held are reported not_merged. An exception of the
// progress callback rolls the open transaction back and is rethrown once the
// parsers have stopped.
merge_summary merge_logs( backend& db, const std::vector< std::string >& files, const merge_options& options = {}, const progress_callback& progress = {} );

// SHA-256 of a byte string, as 64 lowercase hex digits.
std::string sha256_hex( std::string_view bytes );

}  // namespace benchlog::storage
