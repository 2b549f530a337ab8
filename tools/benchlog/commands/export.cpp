// benchlog export DB --to log|json|jsonl|csv -o DIR [--experiment NAME]: a database of
// ompl_benchmark_statistics (or benchlog merge) written back out, one log per
// experiment in OMPL's layout, such that merging the logs into a fresh database
// gives the same database (spec/json.md, "Databases"). The reading is
// sqlite::document_reader's (benchlog/sqlite_reader.hpp): one experiment at a time,
// rows pulled by cursor straight into the log, JSON, JSON Lines and CSV writers.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <ostream>

#include "benchlog/csv.hpp"
#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/sqlite_reader.hpp"
#include "benchlog/value.hpp"
#include "benchlog/writer.hpp"
#include "command.hpp"
#include "output.hpp"
#include "commands/export_postgres.hpp"

namespace benchlog::cli {

namespace {

// A file name from an experiment name: letters, digits, '.', '-' and '_' kept.
std::string file_stem( std::int64_t id, std::size_t width, const std::string& name )
{
   std::string number = std::to_string( id );
   if( number.size() < width ) {
      number.insert( 0, width - number.size(), '0' );
   }
   std::string clean;
   for( char c : name ) {
      const bool keep = ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || ( c >= '0' && c <= '9' ) || c == '.' || c == '-' || c == '_';
      clean += keep ? c : '_';
   }
   return number + '_' + ( clean.empty() ? std::string( "experiment" ) : clean );
}

// Writes `file` through a temporary file and a rename; false (reported) on failure.
template< typename Body >
bool write_file( const std::filesystem::path& file, std::ostream& out, std::ostream& err, Body&& body )
{
   atomic_output output( file.string(), out );
   if( output.ok() ) {
      body( output.stream() );
   }
   if( !output.ok() || !output.commit() ) {
      err << "benchlog export: error: " << output.error() << '\n';
      return false;
   }
   return true;
}

// The four CSV tables written side by side in one pass over the database; their
// columns come first from every experiment's headers (a pass without rows).
int write_tables( const sqlite::document_reader& reader, const std::string& path, const std::filesystem::path& dir, nonfinite_form form, std::ostream& out, std::ostream& err )
{
   std::vector< document > headers;
   for( std::size_t k = 0; k < reader.experiments().size(); ++k ) {
      document_builder builder;
      reader.read_headers( k, builder, path );
      headers.push_back( std::move( builder.result() ) );
   }
   std::vector< const document* > docs;
   for( const auto& d : headers ) {
      docs.push_back( &d );
   }
   const csv::table tables[] = { csv::table::runs, csv::table::progress, csv::table::experiments, csv::table::planners };
   std::vector< std::unique_ptr< atomic_output > > files;
   std::vector< std::unique_ptr< csv::writer > > writers;
   std::vector< handler* > targets;
   for( csv::table t : tables ) {
      files.push_back( std::make_unique< atomic_output >( ( dir / ( std::string( csv::to_string( t ) ) + ".csv" ) ).string(), out ) );
      if( !files.back()->ok() ) {
         err << "benchlog export: error: " << files.back()->error() << '\n';
         return exit_io;
      }
      writers.push_back( std::make_unique< csv::writer >( files.back()->stream(), t, form ) );
      writers.back()->plan( docs );
      writers.back()->write_header();
      targets.push_back( writers.back().get() );
   }
   headers.clear();
   tee_handler all( targets );
   for( std::size_t k = 0; k < reader.experiments().size(); ++k ) {
      for( auto& w : writers ) {
         w->set_experiment_id( reader.experiments()[ k ].id );   // experimentid and experiments.csv's id: the database's
      }
      reader.read( k, all, path );
   }
   for( std::size_t i = 0; i < files.size(); ++i ) {
      writers[ i ]->on_end( layout{} );
      if( !files[ i ]->ok() || !files[ i ]->commit() ) {
         err << "benchlog export: error: " << files[ i ]->error() << '\n';
         return exit_io;
      }
   }
   return exit_ok;
}

int write_files( const sqlite::document_reader& reader, const std::string& path, const std::string& target, const std::filesystem::path& dir, const std::string& nonfinite, std::ostream& out, std::ostream& err )
{
   const auto form = nonfinite_form_from_string( nonfinite );
   if( target == "csv" ) {
      return write_tables( reader, path, dir, form.value_or( nonfinite_form::name ), out, err );
   }
   const auto& experiments = reader.experiments();
   if( target == "jsonl" ) {
      const bool ok = write_file( dir / "runs.jsonl", out, err, [ & ]( std::ostream& os ) {
         json::lines_writer w( os, form.value_or( nonfinite_form::null ) );
         for( std::size_t k = 0; k < experiments.size(); ++k ) {
            w.set_experiment_id( experiments[ k ].id );   // as in runs.csv
            reader.read( k, w, path );
         }
      } );
      return ok ? exit_ok : exit_io;
   }
   std::int64_t max_id = 0;
   for( const auto& e : experiments ) {
      max_id = std::max( max_id, e.id );
   }
   const std::size_t width = std::to_string( max_id ).size();
   for( std::size_t k = 0; k < experiments.size(); ++k ) {
      const std::string stem = file_stem( experiments[ k ].id, width, experiments[ k ].name );
      const bool ok = write_file( dir / ( stem + ( target == "json" ? ".json" : ".log" ) ), out, err, [ & ]( std::ostream& os ) {
         if( target == "json" ) {
            json::document_writer w( os );
            reader.read( k, w );
         }
         else {
            log_events_writer w( os );
            reader.read( k, w );
         }
      } );
      if( !ok ) {
         return exit_io;
      }
   }
   return exit_ok;
}

int run_export( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Write a benchmark database back out as logs, JSON documents or CSV tables.", "benchlog export" );
   std::string path;
   std::string target = "log";
   std::string directory;
   std::string only;
   std::string nonfinite;
   app.add_option( "DB", path, "database written by ompl_benchmark_statistics or benchlog merge" )->required();
   app.add_option( "--to", target, "log (one per experiment), json (one per experiment), jsonl (runs.jsonl: one line per run), csv (runs, progress, experiments, planners) or sqlite (a PostgreSQL DB into the file -o)" )->check( CLI::IsMember( { "log", "json", "jsonl", "csv", "sqlite" } ) );
   app.add_option( "-o,--output", directory, "output directory (created if absent)" )->required();
   app.add_option( "--experiment", only, "only the experiments of this name" );
   app.add_option( "--nonfinite", nonfinite, "NaN and infinity in csv/jsonl: name (csv default: NaN, inf, -inf), overflow (NaN, 1e999, -1e999: for DuckDB) or null (empty; jsonl default)" )->check( CLI::IsMember( { "name", "overflow", "null" } ) );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   if( !nonfinite.empty() && target != "csv" && target != "jsonl" ) {
      err << "benchlog export: error: --nonfinite needs --to csv or --to jsonl\n";
      return exit_usage;
   }
   // PostgreSQL to SQLite (--to sqlite -o FILE).
   if( storage::is_postgres_target( path ) || target == "sqlite" ) {
      return export_postgres( path, target, directory, only, out, err );
   }
   // command.hpp's rule: missing, unreadable or a directory 3; not a benchmark database 1.
   if( const int status = check_input( path, input_kind::database, "benchlog export", err ); status >= 0 ) {
      return status;
   }
   std::unique_ptr< sqlite::document_reader > reader;
   try {
      sqlite::read_options options;
      options.experiment = only;
      reader = std::make_unique< sqlite::document_reader >( path, options );
   }
   catch( const storage::database_error& e ) {
      throw target_error( path, e );
   }
   const auto& experiments = reader->experiments();
   if( !only.empty() && experiments.empty() ) {
      err << "benchlog export: error: " << path << ": no experiment named '" << only << "'\n";
      return exit_invalid;
   }
   std::error_code ec;
   std::filesystem::create_directories( directory, ec );
   if( ec ) {
      err << "benchlog export: error: cannot create " << directory << ": " << ec.message() << '\n';
      return exit_io;
   }
   try {
      return write_files( *reader, path, target, std::filesystem::path( directory ), nonfinite, out, err );
   }
   catch( const storage::database_error& e ) {
      throw target_error( path, e );
   }
}
}  // namespace

BENCHLOG_COMMAND( "export", "write a database back out as logs, JSON, JSON Lines or CSV", run_export );

}  // namespace benchlog::cli
