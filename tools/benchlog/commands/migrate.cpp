// benchlog migrate DB... [--check] [--keep-all-experiments]: upgrades benchmark
// databases in place to the current layout (spec/database.md, "Layouts and migrations").
#include <CLI/CLI.hpp>
#include <algorithm>
#include <ostream>

#include "benchlog/migrate.hpp"
#include "benchlog/postgres_tasks.hpp"
#include "command.hpp"

namespace benchlog::cli {

namespace {

void print_steps( std::ostream& out, const std::string& db, const benchlog::migrate::report& r, const char* verb )
{
   for( const auto& s : r.steps ) {
      out << db << ": " << verb << " step " << s.number << " (" << s.name << ")\n";
      for( const auto& c : s.changes ) {
         out << "  " << c << '\n';
      }
   }
}

// migrate postgresql://... [--check]: creates the layout if it is missing
// (benchlog/postgres_tasks.hpp).
int migrate_postgres( const std::string& database, bool check, bool quiet, std::ostream& out, std::ostream& err )
{
   try {
      const storage::postgres_layout_change r = storage::migrate_postgres( database, check );
      if( r.before > r.current ) {
         err << "benchlog migrate: error: " << r.database << ": benchlog layout " << r.before << " is newer than this benchlog's (" << r.current << ")\n";
         return exit_invalid;
      }
      if( !quiet ) {
         out << r.database << ": "
             << ( r.before == r.current ? "nothing to do: already in the current layout" : r.created ? "created the benchlog tables" : "would create the benchlog tables" )
             << " (PostgreSQL layout " << r.current << ")\n";
      }
      return r.before < r.current && !r.created ? exit_invalid : exit_ok;
   }
   catch( const storage::postgres_unavailable& e ) {
      err << "benchlog migrate: error: " << e.what() << '\n';
      return exit_usage;
   }
   catch( const storage::database_error& e ) {
      err << "benchlog migrate: error: " << storage::shown_target( database ) << ": " << e.what() << '\n';
      return exit_io;
   }
}

int run_migrate( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   namespace m = benchlog::migrate;
   CLI::App app( "Upgrade benchmark databases in place to the current layout, as numbered steps that each run in one transaction "
                 "(spec/database.md). A step that fails leaves the database as it was before that step. "
                 "Exit codes: 0 done or nothing to do, 1 --check found changes or the layout is unknown or newer, 2 usage, 3 I/O or database failure.",
                 "benchlog migrate" );
   std::vector< std::string > files;
   bool check = false;
   bool keep = false;
   bool quiet = false;
   app.add_option( "DB", files, "database files" )->required();
   app.add_flag( "--check", check, "only report what would change (the file is not written); exit 1 if anything would" );
   app.add_flag( "--keep-all-experiments", keep, "keep the all_experiments pseudo-experiments of MoveIt's moveit_benchmark_statistics.py" );
   app.add_flag( "-q,--quiet", quiet, "print errors only" );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }

   int status = exit_ok;
   for( const auto& db : files ) {
      if( storage::is_postgres_target( db ) ) {   // creates the layout if missing
         status = std::max( status, migrate_postgres( db, check, quiet, out, err ) );
         continue;
      }
      // command.hpp's rule: missing, unreadable or a directory 3; not a benchmark database 1.
      if( const int checked = check_input( db, input_kind::database, "benchlog migrate", err ); checked >= 0 ) {
         status = std::max( status, checked );
         continue;
      }
      m::options options;
      options.keep_all_experiments = keep;
      try {
         const m::report r = check ? m::check_file( db, options ) : m::migrate_file( db, options );
         if( !quiet ) {
            out << db << ": layout " << m::to_string( r.before.kind ) << " (" << m::describe( r.before.kind ) << ")"
                << ( r.before.partially_migrated ? ", partially migrated" : "" ) << '\n';
            print_steps( out, db, r, check ? "would apply" : "applied" );
            for( const auto& n : r.notes ) {
               out << db << ": note: " << n << '\n';
            }
            if( !r.changed() ) {
               out << db << ": nothing to do: already in the current layout (benchlog " << m::current_version() << ")\n";
            }
            else if( check ) {
               out << db << ": " << r.steps.size() << " steps would run; run without --check to migrate\n";
            }
            else {
               out << db << ": migrated to the current layout (benchlog " << m::current_version() << ")\n";
            }
         }
         if( check && r.changed() ) {
            status = std::max( status, int( exit_invalid ) );
         }
      }
      catch( const m::error& e ) {
         err << "benchlog migrate: error: " << e.what() << '\n';
         status = std::max( status, m::exit_code( e.error_kind() ) );
      }
   }
   return status;
}

}  // namespace

// --- for commands/merge.cpp: `benchlog merge -d TARGET SOURCE.db...` ------------

std::vector< std::string > take_database_inputs( std::vector< std::string >& inputs )
{
   std::vector< std::string > databases;
   std::vector< std::string > logs;
   for( auto& f : inputs ) {
      ( f != "-" && benchlog::migrate::is_sqlite_file( f ) ? databases : logs ).push_back( std::move( f ) );
   }
   inputs = std::move( logs );
   return databases;
}

int check_merge_target( const std::string& target, const std::vector< std::string >& databases, std::ostream& err )
{
   namespace m = benchlog::migrate;
   const bool url = target.rfind( "postgresql://", 0 ) == 0 || target.rfind( "postgres://", 0 ) == 0 || target.rfind( "pg:", 0 ) == 0;
   if( url ) {
      if( !databases.empty() ) {
         err << "benchlog merge: error: " << databases.front() << ": an SQLite database can be merged into an SQLite target only\n";
         return exit_usage;
      }
      return exit_ok;
   }
   if( !m::is_sqlite_file( target ) ) {
      return exit_ok;   // new, empty, or not a database: the merge itself reports it
   }
   try {
      const m::detected_layout d = m::detect_file( target );
      switch( d.kind ) {
         case m::layout::empty:
         case m::layout::ompl_reference:
         case m::layout::benchlog:
            return exit_ok;
         case m::layout::unknown:
            err << "benchlog merge: error: " << target << ": not a benchmark database layout that benchlog knows; nothing merged\n";
            return exit_invalid;
         case m::layout::benchlog_newer:
            err << "benchlog merge: error: " << target << ": written by a newer benchlog; nothing merged\n";
            return exit_invalid;
         default:
            // Merging into it would stamp it as the current layout while its tables are not.
            err << "benchlog merge: error: " << target << " has the layout " << m::to_string( d.kind ) << " (" << m::describe( d.kind ) << "); run 'benchlog migrate " << target << "' first (it keeps every run); nothing merged\n";
            return exit_invalid;
      }
   }
   catch( const m::error& e ) {
      err << "benchlog merge: error: " << e.what() << '\n';
      return m::exit_code( e.error_kind() );
   }
}

int merge_database_inputs( const std::string& target, const std::vector< std::string >& sources, bool allow_duplicates, bool quiet, std::ostream& out, std::ostream& err )
{
   namespace m = benchlog::migrate;
   int status = exit_ok;
   for( const auto& source : sources ) {
      m::merge_options options;
      options.allow_duplicates = allow_duplicates;
      try {
         const m::merge_report r = m::merge_database_file( target, source, options );
         if( quiet ) {
            continue;
         }
         if( r.migration.changed() ) {
            std::string steps;
            for( const auto& s : r.migration.steps ) {
               steps += ( steps.empty() ? "" : ", " ) + std::to_string( s.number );
            }
            err << source << ": note: a copy of it was migrated from the layout " << m::to_string( r.migration.before.kind ) << " first (steps " << steps << "); the file itself is unchanged\n";
         }
         for( const auto& n : r.notes ) {
            err << source << ": note: " << n << '\n';
         }
         out << target << ": database " << source << " merged (" << r.experiments << " experiments, " << r.runs << " runs, " << r.progress << " progress rows";
         if( r.duplicate_experiments > 0 ) {
            out << ", " << r.duplicate_experiments << " experiments skipped (already in the target)";
         }
         if( !r.columns_added.empty() ) {
            out << ", " << r.columns_added.size() << " columns added";
         }
         out << ")\n";
      }
      catch( const m::error& e ) {
         err << "benchlog merge: error: " << e.what() << '\n';
         status = std::max( status, m::exit_code( e.error_kind() ) );
      }
   }
   return status;
}

BENCHLOG_COMMAND( "migrate", "upgrade benchmark databases of any known layout to the current one", run_migrate );

}  // namespace benchlog::cli
