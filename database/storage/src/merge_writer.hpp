// The writer of a merge: it takes the logs in the order given, each in a savepoint
// of a transaction that commits every few hundred logs or every second (one
// transaction per log for a back end without savepoints; spec/database.md,
// "Merging"); a log is all or nothing, a log merged before is a duplicate.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "benchlog/storage.hpp"
#include "messages.hpp"
#include "row_writer.hpp"

namespace benchlog::storage::detail {

class merge_writer {
public:
   merge_writer( backend& db, const merge_options& options );

   // Writes the log that `in` brings (the log at `index` of the merge).
   log_result write( channel& in, const std::string& file, std::size_t index, const progress_callback& progress );

   // Commits what is open (the end of the merge); throws database_error.
   void flush();

   // Rolls back the open transaction: after a database failure.
   void abandon() noexcept;

   // The first log of a transaction that abandon() rolled back (none: SIZE_MAX):
   // the logs from there on are not in the database, whatever write() said.
   std::size_t lost_from() const noexcept { return m_lost_from; }

   // The views could not be recreated in the transactions of the logs.
   bool views_after_merge() const noexcept { return m_views_after_merge; }
   // merge_options::stop was seen: the last write() rolled its log back.
   bool stopped() const noexcept { return m_stopped; }

private:
   // A log starts: the transaction of its batch (opened for the first log), then
   // its own savepoint. What the writer knows of the schema is read once per
   // transaction: no other writer changes it while the write lock is held.
   void begin_log();

   // The log adds nothing: its savepoint (or its transaction) is rolled back.
   void abandon_log();

   bool due() const;

   // Every batch that merged a log, not only one that adds run columns: the views
   // of a database made by an older tool may be missing or stale.
   void commit_batch();

   bool known( const std::string& hash );
   void experiment( const experiment_message& x, log_result& r );
   void finish( const end_message& e, log_result& r );

   backend& m_db;
   const merge_options& m_options;
   std::unique_ptr< statement > m_find_log;
   std::unique_ptr< statement > m_insert_log;
   const bool m_batches;           // logs in savepoints of a shared transaction
   bool m_skip = false;
   bool m_in_log = false;          // the current log's savepoint (or transaction) is open
   bool m_in_transaction = false;
   bool m_views_after_merge = false;
   bool m_stopped = false;
   std::size_t m_lost_from = std::numeric_limits< std::size_t >::max();
   std::size_t m_index = 0;        // of the current log
   std::size_t m_batch_first = 0;  // the first log of the open transaction
   std::size_t m_batch_merged = 0; // logs merged in it
   std::chrono::steady_clock::time_point m_batch_started;
   std::uint64_t m_size = 0;
   row_writer m_rows;
};

}  // namespace benchlog::storage::detail
