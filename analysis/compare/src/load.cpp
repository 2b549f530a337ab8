// One side's inputs as one SQLite database: `compare` and `report` take logs,
// SQLite databases and PostgreSQL databases (exported to the scratch file) alike.
#include <filesystem>

#include "benchlog/compare.hpp"
#include "benchlog/diagnostic.hpp"
#include "benchlog/migrate.hpp"
#include "benchlog/postgres_tasks.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"

namespace benchlog::compare {

namespace fs = std::filesystem;

bool is_database( const std::string& path )
{
   return benchlog::migrate::is_sqlite_file( path );
}

std::string load_side( const std::vector< std::string >& inputs, const std::string& scratch )
{
   if( inputs.empty() ) {
      throw compare_error( compare_error::kind::usage, "no input" );
   }
   if( inputs.size() == 1 && storage::is_postgres_target( inputs.front() ) ) {
      try {
         storage::export_postgres_to_sqlite( inputs.front(), scratch );
      }
      catch( const storage::postgres_unavailable& e ) {
         throw compare_error( compare_error::kind::usage, e.what() );
      }
      catch( const storage::database_error& e ) {
         throw compare_error( compare_error::kind::io, storage::shown_target( inputs.front() ) + ": " + e.what() );
      }
      return scratch;
   }
   for( const auto& item : inputs ) {
      std::error_code ec;
      if( item != "-" && !fs::exists( item, ec ) ) {
         throw compare_error( compare_error::kind::io, item + ": no such file" );
      }
      if( item != "-" && fs::is_directory( item, ec ) ) {
         throw compare_error( compare_error::kind::io, item + ": is a directory (give its logs: " + item + "/*.log)" );
      }
   }
   if( inputs.size() == 1 && is_database( inputs.front() ) ) {
      return inputs.front();
   }
   for( const auto& item : inputs ) {
      if( is_database( item ) || storage::is_postgres_target( item ) ) {
         throw compare_error( compare_error::kind::usage, storage::shown_target( item ) + ": a database must be the only input of its side (merge logs into it, or give logs only)" );
      }
   }
   try {
      sqlite::connection connection( scratch );
      sqlite::backend backend( connection );
      backend.begin();
      backend.ensure_schema();
      backend.commit();
      storage::merge_options options;
      options.views = false;
      const storage::merge_summary summary = storage::merge_logs( backend, inputs, options );
      if( summary.database_failed ) {
         throw compare_error( compare_error::kind::io, summary.database_error );
      }
      for( const auto& log : summary.logs ) {
         if( log.outcome == storage::log_outcome::rejected ) {
            const diagnostic* d = log.first_error();
            throw compare_error( compare_error::kind::invalid, ( d != nullptr ? format_text( *d ) : std::string() ) + log.file + ": cannot be read as a benchmark log (nor is it an SQLite database)" );
         }
      }
   }
   catch( const storage::database_error& e ) {
      throw compare_error( compare_error::kind::io, e.what() );
   }
   return scratch;
}

}  // namespace benchlog::compare
