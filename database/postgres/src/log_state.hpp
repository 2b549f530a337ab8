// The state of the PostgreSQL back end: the columns it knows, the id ranges it
// holds, and the log in flight, collected on the client and sent in one short
// transaction when it commits (flush).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "benchlog/postgres.hpp"
#include "detail.hpp"
#include "spool.hpp"
#include "values.hpp"
#include "writer_sql.hpp"

namespace benchlog::postgres {

struct backend::state {
   explicit state( connection& c ) : conn( c ) {}

   connection& conn;
   PGconn* pg() const noexcept { return conn.get(); }

   bool in_log = false;   // between begin() and commit() / rollback()
   bool pg_txn = false;   // the log's transaction is open on the server
   std::uint64_t generation = 0;   // one per log: copy groups belong to one

   std::map< storage::table, std::vector< column > > columns;

   struct sequence {
      std::string name;
      std::int64_t increment = 0;
      std::int64_t next = 0;
      std::int64_t end = 0;   // exclusive
   };
   std::map< storage::table, sequence > sequences;

   // The log in flight.
   std::int64_t experiment = 0;
   int position = 0;
   struct config {
      std::int64_t id;
      std::string name;
      std::string settings;
   };
   std::vector< config > new_configs;
   struct use {
      std::int64_t experiment;
      int position;
      std::int64_t planner;
   };
   std::vector< use > uses;
   struct new_column {
      storage::table table;
      std::string name;
      std::string declared_type;
   };
   std::vector< new_column > new_columns;   // added by this log: created with it
   struct pending {
      std::string sql;   // as the writer wrote it: resolved when sent
      detail::params values;
      bool is_enum = false;
      std::string enum_name;
      std::int64_t enum_value = 0;
   };
   std::vector< pending > statements;
   struct copy_group {
      storage::table table;
      std::vector< std::string > columns;   // as the writer named them
      spool data;
   };
   std::vector< copy_group > copies;
   // Progress samples of the current run (a run's samples come together): a second
   // one at the same time is dropped.
   std::unordered_set< detail::progress_key, detail::progress_key_hash > progress_seen;
   std::int64_t progress_run = 0;
   std::optional< pending > logs_insert;

   void clear_log()
   {
      in_log = false;
      pg_txn = false;
      ++generation;
      experiment = 0;
      position = 0;
      if( !new_columns.empty() ) {
         columns.clear();   // forget the columns of a log that did not commit
      }
      new_columns.clear();
      new_configs.clear();
      uses.clear();
      statements.clear();
      copies.clear();
      progress_seen.clear();
      progress_run = 0;
      logs_insert.reset();
   }

   // Runs a statement at once. Outside the log's transaction a broken connection
   // (a restarted server) is opened again and the statement run once more.
   detail::result run( const std::string& sql, const detail::params& values, ExecStatusType expected )
   {
      try {
         return detail::exec_params( pg(), sql, values, expected );
      }
      catch( const error& ) {
         if( pg_txn || !conn.broken() || !conn.reconnect() ) {
            throw;
         }
      }
      return detail::exec_params( pg(), sql, values, expected );
   }

   std::vector< column >& columns_of( storage::table t )
   {
      auto it = columns.find( t );
      if( it == columns.end() ) {
         it = columns.emplace( t, postgres::table_columns( conn, t ) ).first;
      }
      return it->second;
   }

   void reload( storage::table t )
   {
      columns[ t ] = postgres::table_columns( conn, t );
   }

   const column* find_column( storage::table t, std::string_view name )
   {
      for( const auto& c : columns_of( t ) ) {
         if( detail::iequals( c.name, name ) ) {
            return &c;
         }
      }
      return nullptr;
   }

   detail::pg_kind kind_of_physical( storage::table t, std::string_view pg_name )
   {
      for( const auto& c : columns_of( t ) ) {
         if( c.pg_name == pg_name ) {
            return detail::kind_of( c.pg_type );
         }
      }
      return detail::pg_kind::text;
   }

   // The writer's SQL with the physical column names, and its shape.
   detail::analysis analyze( const std::string& sql );

   // The log's transaction: the hash first (a concurrent merge of the same log
   // waits here, then sees it), then planner configurations, enums (each sorted,
   // so that writers take keys in one order), the other rows, COPY. Returns the
   // rows the hash insert added (1 when there is none).
   std::int64_t flush();
   std::int64_t flush_once();

   // The log's new columns, first thing in its transaction: under the schema lock,
   // before any table lock, so that the exclusive lock of ALTER TABLE waits only
   // for writers that hold all theirs (no cycle); a column another writer added
   // meanwhile (in any spelling) is taken as it is. A log that does not commit
   // leaves no column behind, as in SQLite.
   void add_columns();

   // Runs a COPY ... FROM STDIN with the spooled text.
   void copy( const std::string& command, const spool& data );
};

namespace detail {

// A statement of the writer over the state: COPY for the inserts into runs and
// progress while a log is in flight, a query otherwise (statements.cpp).
std::unique_ptr< storage::statement > make_statement( backend::state& s, analysis a );

}  // namespace detail

}  // namespace benchlog::postgres
