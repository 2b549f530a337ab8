// A benchmark database (ompl_benchmark_statistics' or benchlog merge's) read back
// as logs: one experiment at a time, as the parser's events or as a document, such
// that writing each as a log and merging the logs into a fresh database gives the
// same database (spec/json.md, "Databases"). The one home of the database-to-log
// mapping: export, Python and serve call it.
//
//    benchlog::sqlite::document_reader db( "runs.db" );
//    for( std::size_t k = 0; k < db.experiments().size(); ++k ) {
//       benchlog::json::document_writer w( out );
//       db.read( k, w );                       // rows pulled by cursor
//    }
//
// Memory: the plan of the planner blocks (a few bytes per block and column) and
// one row; a document (read_document) holds one experiment.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "benchlog/model.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/storage.hpp"

namespace benchlog::sqlite {

struct read_options {
   std::string experiment;   // only the experiments of this name; empty: all
};

struct experiment_entry {
   std::int64_t id = 0;   // experiments.id
   std::string name;
};

// Opens the file untrusted and read-only (benchlog/sqlite_connection.hpp) and plans
// every block before a row is handed out: a run whose planner is missing from
// plannerConfigs, a missing table or an unreadable file fails here
// (storage::database_error), so that a writer fed by read() starts only on a
// database that reads to the end.
class document_reader {
public:
   explicit document_reader( const std::string& path, const read_options& options = {} );
   ~document_reader();
   document_reader( const document_reader& ) = delete;
   document_reader& operator=( const document_reader& ) = delete;

   // The experiments read, in id order.
   const std::vector< experiment_entry >& experiments() const noexcept;

   // Experiment k as the parser sends a log: on_begin( name ), the preamble, each
   // planner block with its runs and progress (cells set, no line text), on_end.
   void read( std::size_t k, handler& h, const std::string& name = "-" ) const;
   // The same events without runs and progress rows (headers and counts only).
   void read_headers( std::size_t k, handler& h, const std::string& name = "-" ) const;
   // Experiment k as a document (memory: the experiment).
   document read_document( std::size_t k ) const;

private:
   struct impl;
   std::unique_ptr< impl > m;
};

// Each experiment's document in id order, one at a time.
void read_documents( const std::string& path, const read_options& options, const std::function< void( const experiment_entry&, document&& ) >& callback );

}  // namespace benchlog::sqlite
