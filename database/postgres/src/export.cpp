// PostgreSQL to SQLite: the database one `benchlog merge` of the same logs builds,
// in the order of their experiment ids, numbered from 1 as that merge numbers
// (spec/database.md, "PostgreSQL", "Export").
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "benchlog/atomic_file.hpp"
#include "benchlog/sqlite.hpp"
#include "detail.hpp"

namespace benchlog::postgres {

namespace {

using detail::result;

// Runs a query and hands its rows over one at a time (libpq's single-row mode),
// so that a table of any size passes through bounded memory.
void for_each_row( PGconn* c, const std::string& sql, const std::vector< std::string >& values, const std::function< void( const result& ) >& row )
{
   std::vector< const char* > p;
   for( const auto& v : values ) {
      p.push_back( v.c_str() );
   }
   if( PQsendQueryParams( c, sql.c_str(), int( p.size() ), nullptr, p.data(), nullptr, nullptr, 0 ) != 1 ) {
      detail::check( c, result(), PGRES_TUPLES_OK, "while sending: " + sql );
   }
   PQsetSingleRowMode( c );
   result failed;
   std::exception_ptr thrown;
   const std::string doing = "while running: " + sql;
   while( PGresult* r = detail::next_result( c, doing ) ) {
      result one( r );
      const auto status = PQresultStatus( r );
      if( status == PGRES_SINGLE_TUPLE ) {
         if( !thrown ) {
            try {
               row( one );
            }
            catch( ... ) {
               thrown = std::current_exception();
            }
         }
      }
      else if( status != PGRES_TUPLES_OK && failed.get() == nullptr ) {
         failed = std::move( one );
      }
   }
   if( thrown ) {
      std::rethrow_exception( thrown );
   }
   if( failed.get() != nullptr ) {
      detail::check( c, failed, PGRES_TUPLES_OK, "while running: " + sql );
   }
}

enum class kind { text, integer, real };

kind kind_of( const column& c ) noexcept
{
   if( c.pg_type == "bigint" || c.pg_type == "integer" || c.pg_type == "smallint" ) {
      return kind::integer;
   }
   if( c.pg_type == "double precision" || c.pg_type == "real" ) {
      return kind::real;
   }
   return kind::text;
}

// A statement of the SQLite layer with the binding of PostgreSQL values.
class sqlite_statement : public sqlite::statement {
public:
   using sqlite::statement::statement;

   void bind_int( int i, std::int64_t v ) { bind( i, v ); }
   void bind_text( int i, std::string_view v ) { bind( i, v ); }
   // A PostgreSQL value as the merge bound it: numbers of numeric columns as
   // numbers, text as text (SQLite's column affinity then does what it did).
   void bind_value( int i, const result& r, int column, kind k )
   {
      if( r.null( 0, column ) ) {
         return;   // bindings are cleared to NULL
      }
      const std::string_view t = r.text( 0, column );
      if( k == kind::integer ) {
         std::int64_t v = 0;
         const auto [ p, ec ] = std::from_chars( t.data(), t.data() + t.size(), v );
         if( ec == std::errc() && p == t.data() + t.size() ) {
            bind( i, v );
            return;
         }
      }
      else if( k == kind::real ) {
         const std::string s( t );
         char* end = nullptr;
         const double v = std::strtod( s.c_str(), &end );   // also Infinity, -Infinity
         if( end == s.c_str() + s.size() && !s.empty() ) {
            bind( i, v );
            return;
         }
      }
      bind( i, t );
   }
   // Runs the insert, then clears it for the next row.
   void run()
   {
      step();
      reset();
   }
};

std::string select_list( const std::vector< column >& columns, std::size_t from, const std::string& qualifier = {} )
{
   std::string out;
   for( std::size_t i = from; i < columns.size(); ++i ) {
      out += ", " + qualifier + storage::quote_identifier( columns[ i ].pg_name );
   }
   return out;
}

std::string insert_sql( const std::string& table, const std::vector< std::string >& names )
{
   std::string columns;
   std::string values;
   for( std::size_t i = 0; i < names.size(); ++i ) {
      columns += ( i == 0 ? "" : ", " ) + storage::quote_identifier( names[ i ] );
      values += ( i == 0 ? "?" : ", ?" );
   }
   return "INSERT INTO " + storage::quote_identifier( table ) + " (" + columns + ") VALUES (" + values + ")";
}

// The SQLite columns a table starts with (create_schema), by name.
std::size_t fixed_count( storage::table t ) noexcept
{
   switch( t ) {
      case storage::table::experiments:
         return 12;
      case storage::table::runs:
         return 3;
      case storage::table::progress:
         return 2;
      default:
         return 0;
   }
}

class exporter {
public:
   exporter( connection& from, sqlite3* to, const export_options& options ) : m_pg( from.get() ), m_conn( from ), m_db( to ), m_options( options ) {}

   export_summary run()
   {
      for( const auto t : { storage::table::experiments, storage::table::runs, storage::table::progress } ) {
         m_columns[ t ] = table_columns( m_conn, t );
         if( m_columns[ t ].size() < fixed_count( t ) ) {
            throw error( std::string( "not a benchmark database: table " ) + storage::table_name( t ) + " is missing or lacks columns", true );
         }
      }
      experiments();
      add_columns();
      write_experiments();
      planners();
      enums();
      runs_and_progress();
      orphan_planners();
      logs();
      if( m_summary.experiments > 0 ) {
         sqlite::create_views( m_db );
      }
      return m_summary;
   }

private:
   // The experiments to export, in id order, numbered from 1.
   void experiments()
   {
      const auto& columns = m_columns[ storage::table::experiments ];
      std::string sql = "SELECT \"id\"" + select_list( columns, 1 ) + " FROM \"experiments\"";
      std::vector< std::string > values;
      if( !m_options.experiment.empty() ) {
         sql += " WHERE \"name\" = $1";
         values.push_back( m_options.experiment );
      }
      sql += " ORDER BY \"id\"";
      for_each_row( m_pg, sql, values, [ & ]( const result& r ) {
         m_experiments.push_back( r.integer( 0, 0 ) );
      } );
      for( std::size_t i = 0; i < m_experiments.size(); ++i ) {
         m_experiment_ids[ m_experiments[ i ] ] = std::int64_t( i + 1 );
      }
   }

   std::string selected_experiments() const
   {
      std::string out = "{";
      for( std::size_t i = 0; i < m_experiments.size(); ++i ) {
         out += ( i == 0 ? "" : "," ) + std::to_string( m_experiments[ i ] );
      }
      return out + "}";
   }

   // The property columns, in the PostgreSQL order. With --experiment, those the
   // selected experiments have a value in (the others came from other logs).
   void add_columns()
   {
      for( const auto t : { storage::table::experiments, storage::table::runs, storage::table::progress } ) {
         auto& columns = m_columns[ t ];
         std::vector< bool > keep( columns.size(), true );
         const std::size_t fixed = fixed_count( t );
         if( !m_options.experiment.empty() && columns.size() > fixed ) {
            std::string counts;
            for( std::size_t i = fixed; i < columns.size(); ++i ) {
               counts += std::string( i == fixed ? "" : ", " ) + "count(x." + storage::quote_identifier( columns[ i ].pg_name ) + ")";
            }
            std::string sql;
            if( t == storage::table::experiments ) {
               sql = "SELECT " + counts + " FROM \"experiments\" x WHERE x.\"id\" = ANY($1::bigint[])";
            }
            else if( t == storage::table::runs ) {
               sql = "SELECT " + counts + " FROM \"runs\" x WHERE x.\"experimentid\" = ANY($1::bigint[])";
            }
            else {
               sql = "SELECT " + counts + " FROM \"progress\" x JOIN \"runs\" r ON r.\"id\" = x.\"runid\" WHERE r.\"experimentid\" = ANY($1::bigint[])";
            }
            const auto r = detail::exec_params( m_pg, sql, { selected_experiments() } );
            for( std::size_t i = fixed; i < columns.size(); ++i ) {
               keep[ i ] = r.integer( 0, int( i - fixed ) ) > 0;
            }
         }
         std::vector< column > kept;
         for( std::size_t i = 0; i < columns.size(); ++i ) {
            if( keep[ i ] ) {
               kept.push_back( columns[ i ] );
            }
         }
         columns = std::move( kept );
         for( std::size_t i = fixed; i < columns.size(); ++i ) {
            std::string sql = "ALTER TABLE " + storage::quote_identifier( storage::table_name( t ) ) + " ADD COLUMN " + storage::quote_identifier( columns[ i ].name );
            if( !columns[ i ].declared_type.empty() ) {
               sql += " " + columns[ i ].declared_type;
            }
            sqlite_statement( m_db, sql ).run();
         }
      }
   }

   std::vector< std::string > names( storage::table t ) const
   {
      std::vector< std::string > out;
      for( const auto& c : m_columns.at( t ) ) {
         out.push_back( c.name );
      }
      return out;
   }

   void write_experiments()
   {
      const auto& columns = m_columns[ storage::table::experiments ];
      sqlite_statement insert( m_db, insert_sql( "experiments", names( storage::table::experiments ) ) );
      std::string sql = "SELECT \"id\"" + select_list( columns, 1 ) + " FROM \"experiments\" WHERE \"id\" = ANY($1::bigint[]) ORDER BY \"id\"";
      for_each_row( m_pg, sql, { selected_experiments() }, [ & ]( const result& r ) {
         insert.bind_int( 1, m_experiment_ids.at( r.integer( 0, 0 ) ) );
         for( std::size_t i = 1; i < columns.size(); ++i ) {
            insert.bind_value( int( i + 1 ), r, int( i ), kind_of( columns[ i ] ) );
         }
         insert.run();
         ++m_summary.experiments;
      } );
   }

   // Planner configurations in the order the logs met them (benchlog_planner_uses),
   // as one merge would have created them.
   void planners()
   {
      for_each_row( m_pg, "SELECT \"id\", \"name\", \"settings\" FROM \"plannerConfigs\" ORDER BY \"id\"", {}, [ & ]( const result& r ) {
         m_configs[ r.integer( 0, 0 ) ] = { r.null( 0, 1 ) ? std::nullopt : std::optional< std::string >( r.text( 0, 1 ) ), r.null( 0, 2 ) ? std::nullopt : std::optional< std::string >( r.text( 0, 2 ) ) };
      } );
      m_insert_config = std::make_unique< sqlite_statement >( m_db, "INSERT INTO \"plannerConfigs\" (\"id\", \"name\", \"settings\") VALUES (?, ?, ?)" );
      for_each_row( m_pg, "SELECT \"experimentid\", \"plannerid\" FROM \"benchlog_planner_uses\" WHERE \"experimentid\" = ANY($1::bigint[]) ORDER BY \"experimentid\", \"position\"", { selected_experiments() }, [ & ]( const result& r ) {
         planner_id( r.integer( 0, 1 ) );
      } );
   }

   std::int64_t planner_id( std::int64_t pg_id )
   {
      const auto it = m_planner_ids.find( pg_id );
      if( it != m_planner_ids.end() ) {
         return it->second;
      }
      const std::int64_t id = std::int64_t( m_planner_ids.size() + 1 );
      m_planner_ids.emplace( pg_id, id );
      // Written at once, as the merge writes a configuration before its runs.
      const auto config = m_configs.find( pg_id );
      if( config == m_configs.end() ) {
         throw error( "a run names planner configuration " + std::to_string( pg_id ) + ", which plannerConfigs does not have", true );
      }
      m_insert_config->bind_int( 1, id );
      if( config->second.first ) {
         m_insert_config->bind_text( 2, *config->second.first );
      }
      if( config->second.second ) {
         m_insert_config->bind_text( 3, *config->second.second );
      }
      m_insert_config->run();
      ++m_summary.planners;
      return id;
   }

   // Configurations no log used (inserted by hand) are kept, after the others.
   void orphan_planners()
   {
      if( m_options.experiment.empty() ) {
         for( const auto& c : m_configs ) {
            planner_id( c.first );
         }
      }
   }

   // Enums in the order they were added (the first log to declare a value gave it).
   void enums()
   {
      sqlite_statement insert( m_db, "INSERT INTO \"enums\" (\"name\", \"value\", \"description\") VALUES (?, ?, ?) ON CONFLICT DO NOTHING" );
      for_each_row( m_pg, "SELECT \"name\", \"value\", \"description\" FROM \"enums\" ORDER BY ctid", {}, [ & ]( const result& r ) {
         insert.bind_value( 1, r, 0, kind::text );
         insert.bind_value( 2, r, 1, kind::integer );
         insert.bind_value( 3, r, 2, kind::text );
         insert.run();
      } );
   }

   void runs_and_progress()
   {
      const auto& run_columns = m_columns[ storage::table::runs ];
      const auto& progress_columns = m_columns[ storage::table::progress ];
      sqlite_statement insert_run( m_db, insert_sql( "runs", names( storage::table::runs ) ) );
      sqlite_statement insert_progress( m_db, insert_sql( "progress", names( storage::table::progress ) ) );
      const std::string select_runs = "SELECT \"id\", \"plannerid\"" + select_list( run_columns, 3 ) + " FROM \"runs\" WHERE \"experimentid\" = $1 ORDER BY \"id\"";
      // Samples in the order they were written (a log's COPY keeps it).
      const std::string select_progress = "SELECT p.\"runid\"" + select_list( progress_columns, 1, "p." ) + " FROM \"progress\" p JOIN \"runs\" r ON r.\"id\" = p.\"runid\" WHERE r.\"experimentid\" = $1 ORDER BY p.\"runid\", p.ctid";
      std::int64_t next_run = 1;
      for( const std::int64_t experiment : m_experiments ) {
         std::map< std::int64_t, std::int64_t > run_ids;
         const std::int64_t experiment_id = m_experiment_ids.at( experiment );
         for_each_row( m_pg, select_runs, { std::to_string( experiment ) }, [ & ]( const result& r ) {
            const std::int64_t id = next_run++;
            run_ids[ r.integer( 0, 0 ) ] = id;
            insert_run.bind_int( 1, id );
            insert_run.bind_int( 2, experiment_id );
            if( r.null( 0, 1 ) ) {
               // no planner: left NULL
            }
            else {
               insert_run.bind_int( 3, planner_id( r.integer( 0, 1 ) ) );
            }
            for( std::size_t i = 3; i < run_columns.size(); ++i ) {
               insert_run.bind_value( int( i + 1 ), r, int( i - 1 ), kind_of( run_columns[ i ] ) );
            }
            insert_run.run();
            ++m_summary.runs;
         } );
         if( run_ids.empty() ) {
            continue;
         }
         for_each_row( m_pg, select_progress, { std::to_string( experiment ) }, [ & ]( const result& r ) {
            insert_progress.bind_int( 1, run_ids.at( r.integer( 0, 0 ) ) );
            for( std::size_t i = 1; i < progress_columns.size(); ++i ) {
               insert_progress.bind_value( int( i + 1 ), r, int( i ), kind_of( progress_columns[ i ] ) );
            }
            insert_progress.run();
            ++m_summary.progress;
         } );
      }
   }

   void logs()
   {
      sqlite_statement insert( m_db, "INSERT INTO \"benchlog_logs\" (\"hash\", \"file\", \"merged_at\", \"experimentid\") VALUES (?, ?, ?, ?)" );
      for_each_row( m_pg, "SELECT \"hash\", \"file\", \"merged_at\", \"experimentid\" FROM \"benchlog_logs\" WHERE \"experimentid\" = ANY($1::bigint[]) ORDER BY \"experimentid\", ctid", { selected_experiments() }, [ & ]( const result& r ) {
         insert.bind_value( 1, r, 0, kind::text );
         insert.bind_value( 2, r, 1, kind::text );
         insert.bind_value( 3, r, 2, kind::text );
         insert.bind_int( 4, m_experiment_ids.at( r.integer( 0, 3 ) ) );
         insert.run();
      } );
   }

   PGconn* m_pg;
   connection& m_conn;
   sqlite3* m_db;
   const export_options& m_options;
   std::map< storage::table, std::vector< column > > m_columns;
   std::vector< std::int64_t > m_experiments;
   std::map< std::int64_t, std::int64_t > m_experiment_ids;
   std::map< std::int64_t, std::int64_t > m_planner_ids;
   std::map< std::int64_t, std::pair< std::optional< std::string >, std::optional< std::string > > > m_configs;
   std::unique_ptr< sqlite_statement > m_insert_config;
   export_summary m_summary;
};

}  // namespace

export_summary export_to_sqlite( connection& from, const std::string& path, const export_options& options )
{
   // Beside the target with its mode (a new one: 0666 less the umask), removed unless renamed.
   benchlog::detail::atomic_file temporary( path, ".benchlog-", true );
   if( !temporary.ok() ) {
      throw storage::database_error( temporary.error() );
   }
   export_summary summary;
   {
      sqlite::connection db( temporary.path() );
      db.execute( "PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF" );
      db.execute( "BEGIN" );
      // Planner configurations are written after the runs that name them.
      db.execute( "PRAGMA defer_foreign_keys = ON" );
      sqlite::create_schema( db.get() );
      // One snapshot of the server, however many writers go on meanwhile.
      detail::exec( from.get(), "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY" );
      try {
         if( layout_version( from ) == 0 && table_columns( from, storage::table::experiments ).empty() ) {
            throw error( "not a benchmark database: no table experiments", true );
         }
         summary = exporter( from, db.get(), options ).run();
         detail::exec( from.get(), "COMMIT" );
      }
      catch( ... ) {
         detail::rollback( from.get() );
         throw;
      }
      db.execute( "COMMIT" );
   }
   if( !options.experiment.empty() && summary.experiments == 0 ) {
      return summary;   // no such experiment: no file
   }
   // synchronous = OFF above: atomic_file syncs the file before it appears, then the directory.
   if( !temporary.commit() ) {
      throw storage::database_error( temporary.error() );
   }
   return summary;
}

}  // namespace benchlog::postgres
