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
   catch( const storage::database_error& e ) {   // said, and on with the next database
      return print_error( "benchlog migrate", target_error( database, e ), err );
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
      try {   // a database that cannot be migrated: said, and on with the next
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
      catch( const error& e ) {
         status = std::max( status, print_error( "benchlog migrate", e, err ) );
      }
   }
   return status;
}

}  // namespace

BENCHLOG_COMMAND( "migrate", "upgrade benchmark databases of any known layout to the current one", run_migrate );

}  // namespace benchlog::cli
