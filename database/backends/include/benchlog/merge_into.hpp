// `benchlog merge -d TARGET INPUT...` as one library call, for every front end
// (the command, Python, serve): the checks of the target, logs and SQLite databases
// as inputs, --replace (a new database beside the target, renamed into place only
// when every input merged), the MySQL dump, the file-mode rule and the clean-up of
// what an interrupted or failed merge created (spec/database.md, "Merging").
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "benchlog/error.hpp"
#include "benchlog/migrate.hpp"
#include "benchlog/storage.hpp"

namespace benchlog::storage {

struct merge_into_options {
   merge_options merge;     // allow_duplicates, jobs, commit_every, stop (an interrupt)
   bool replace = false;    // build a new database, put in place of the target only if every input merged
   bool views = false;      // recreate the views even when no log merged (a merge recreates them anyway)
   std::string mysql;       // also write the database as a MySQL dump to this file ("": none)
   // Told each temporary file (true: created, false: removed or renamed into place),
   // `sqlite` when its -journal, -wal and -shm files belong to it: for a front end
   // that removes them when a second signal ends the process at once.
   std::function< void( const std::string& path, bool sqlite, bool created ) > temporary;
};

// What stopped a merge (nullopt: nothing), as the kind of a benchlog::error:
//   invalid   the target's layout (nothing merged), or a database input that is not one
//   usage     options that do not go together, PostgreSQL in a build without it
//   io        a file cannot be created, read or renamed; the database failed
using merge_failure = std::optional< error::kind >;

struct database_input_result {
   std::string file;
   merge_failure failure;   // nullopt: merged
   std::string error;                              // else why not
   migrate::merge_report report;                   // merged: what it added
};

struct merge_into_result {
   std::string target;      // as shown: a PostgreSQL password replaced by ***
   merge_summary summary;   // the logs (SQLite inputs are in `databases`)
   std::vector< database_input_result > databases;
   merge_failure failure;
   std::string error;       // the failure's message, e.g. "cannot create a file in /nonexistent: ..."
   int error_number = 0;    // a file that could not be created: its errno, and
   std::string error_file;  // the directory it was to be created in
   bool nothing_merged = false;   // the failure came before any input was read
   bool left_as_it_was = false;   // replace: an input did not merge, the target is untouched
   bool replaced = false;         // replace: the new database is in place

   // Logs or databases that did not merge because they are invalid or unreadable.
   bool rejected() const noexcept;
   // The logs whose data is in the target now (0 for an unreplaced --replace).
   std::size_t committed() const noexcept;
};

// Never throws for an input or a database failure (they are in the result); an
// exception of `progress` (Python's KeyboardInterrupt) is rethrown after the
// temporary files are removed and the merged logs committed (or, with replace,
// the target left as it was).
merge_into_result merge_into( const std::string& target, const std::vector< std::string >& inputs, const merge_into_options& options = {}, const progress_callback& progress = {} );

}  // namespace benchlog::storage
