// merge_into(): the steps of `benchlog merge` and of Python's merge() in one place.
#include "benchlog/merge_into.hpp"

#include <filesystem>
#include <fstream>
#include <memory>

#include "benchlog/atomic_file.hpp"
#include "benchlog/backends.hpp"
#include "benchlog/sqlite.hpp"

namespace benchlog::storage {

namespace {

namespace mg = benchlog::migrate;

std::string directory_of( const std::string& path )
{
   const std::filesystem::path p( path );
   return p.has_parent_path() ? p.parent_path().string() : std::string( "." );
}

// A detail::atomic_file that the front end is told of (merge_into_options::temporary).
class temporary_beside {
public:
   temporary_beside( const std::string& target, const char* tag, bool sqlite, const merge_into_options& options )
      : m_file( target, tag, sqlite ), m_sqlite( sqlite ), m_options( options )
   {
      if( m_file.ok() && m_options.temporary ) {
         m_options.temporary( m_file.path(), m_sqlite, true );
      }
   }
   ~temporary_beside() { told_gone( m_file.path() ); }
   temporary_beside( const temporary_beside& ) = delete;
   temporary_beside& operator=( const temporary_beside& ) = delete;

   detail::atomic_file& file() noexcept { return m_file; }

   bool rename_into_place( std::string& error )
   {
      const std::string path = m_file.path();
      const bool renamed = m_file.commit();
      // After the rename: a signal before it still finds the file to remove.
      told_gone( path );
      if( !renamed ) {
         error = m_file.error();
      }
      return renamed;
   }

private:
   void told_gone( const std::string& path )
   {
      if( !m_told && !path.empty() && m_options.temporary ) {
         m_options.temporary( path, m_sqlite, false );
      }
      m_told = true;
   }
   detail::atomic_file m_file;
   bool m_sqlite;
   const merge_into_options& m_options;
   bool m_told = false;
};

// Refuses a target that merging would misstamp (an older layout: migrate first).
merge_failure check_target( const std::string& target, std::string& error )
{
   if( !mg::is_sqlite_file( target ) ) {
      return std::nullopt;   // new, empty, or not a database: opening it reports it
   }
   try {
      const mg::detected_layout d = mg::detect_file( target );
      switch( d.kind ) {
         case mg::layout::empty:
         case mg::layout::ompl_reference:
         case mg::layout::benchlog:
            return std::nullopt;
         case mg::layout::unknown:
            error = target + ": not a benchmark database layout that benchlog knows; nothing merged";
            return benchlog::error::kind::invalid;
         case mg::layout::benchlog_newer:
            error = target + ": written by a newer benchlog; nothing merged";
            return benchlog::error::kind::invalid;
         default:
            // Merging into it would stamp it as the current layout while its tables are not.
            error = target + " has the layout " + mg::to_string( d.kind ) + " (" + mg::describe( d.kind ) + "); run 'benchlog migrate " + target + "' first (it keeps every run); nothing merged";
            return benchlog::error::kind::invalid;
      }
   }
   catch( const mg::error& e ) {
      error = e.what();
      return e.error_kind();
   }
}

merge_failure refuse( merge_into_result& r, merge_failure f, std::string message )
{
   r.failure = f;
   r.error = std::move( message );
   r.nothing_merged = true;
   return f;
}

}  // namespace

bool merge_into_result::rejected() const noexcept
{
   if( summary.rejected > 0 ) {
      return true;
   }
   for( const auto& d : databases ) {
      if( d.failure != std::nullopt ) {
         return true;
      }
   }
   return false;
}

std::size_t merge_into_result::committed() const noexcept
{
   return left_as_it_was ? 0 : summary.merged;
}

merge_into_result merge_into( const std::string& target, const std::vector< std::string >& all_inputs, const merge_into_options& options, const progress_callback& progress )
{
   merge_into_result r;
   const bool postgres = is_postgres_target( target );
   r.target = postgres ? shown_target( target ) : target;

   // SQLite inputs are databases, merged whole after the logs (benchlog::migrate).
   std::vector< std::string > logs;
   std::vector< std::string > databases;
   for( const auto& f : all_inputs ) {
      ( f != "-" && mg::is_sqlite_file( f ) ? databases : logs ).push_back( f );
   }
   if( postgres ) {
      if( !databases.empty() ) {
         refuse( r, benchlog::error::kind::usage, databases.front() + ": an SQLite database can be merged into an SQLite target only" );
         return r;
      }
      if( options.replace || !options.mysql.empty() ) {
         refuse( r, benchlog::error::kind::usage, "--replace and --mysql are for SQLite files; export a PostgreSQL database with benchlog export --to sqlite" );
         return r;
      }
      if( !postgres_available() ) {
         refuse( r, benchlog::error::kind::usage, postgres_unavailable( target ).what() );
         return r;
      }
   }
   else {
      std::string error;
      if( const merge_failure f = check_target( target, error ); f != std::nullopt ) {
         refuse( r, f, error );
         return r;
      }
   }

   // Every file this merge writes can be created before anything is merged.
   std::unique_ptr< temporary_beside > dump;
   if( !options.mysql.empty() ) {
      dump = std::make_unique< temporary_beside >( options.mysql, ".tmp-", false, options );
      if( !dump->file().ok() ) {
         refuse( r, benchlog::error::kind::io, dump->file().error() + "; nothing merged" );
         r.error_number = dump->file().error_number();
         r.error_file = directory_of( options.mysql );
         return r;
      }
   }
   std::unique_ptr< temporary_beside > fresh;
   if( options.replace ) {
      fresh = std::make_unique< temporary_beside >( target, ".benchlog-", true, options );
      if( !fresh->file().ok() ) {
         refuse( r, benchlog::error::kind::io, fresh->file().error() );
         r.error_number = fresh->file().error_number();
         r.error_file = directory_of( target );
         return r;
      }
   }
   const std::string work = fresh ? fresh->file().path() : target;

   try {
      const std::unique_ptr< backend > db = open_backend( work );
      // The file is a database from the start, even if no log merges.
      db->begin();
      db->ensure_schema();
      db->commit();
      r.summary = merge_logs( *db, logs, options.merge, progress );
      const auto stopped = [ & ] { return options.merge.stop != nullptr && options.merge.stop->load(); };
      if( !r.summary.database_failed && !r.summary.interrupted ) {
         for( const auto& source : databases ) {
            if( stopped() ) {
               r.summary.interrupted = true;
               break;
            }
            database_input_result d;
            d.file = source;
            mg::merge_options o;
            o.allow_duplicates = options.merge.allow_duplicates;
            try {
               d.report = mg::merge_database_file( work, source, o );
            }
            catch( const mg::error& e ) {
               d.failure = e.error_kind();
               d.error = e.what();
            }
            r.databases.push_back( std::move( d ) );
         }
      }
      if( options.views && !r.summary.database_failed && r.summary.merged == 0 ) {
         db->update_views();
      }
      if( r.summary.database_failed ) {
         r.failure = benchlog::error::kind::io;
         r.error = r.target + ": " + r.summary.database_error;
      }
      else if( dump && !r.summary.interrupted ) {
         std::ofstream file( dump->file().path(), std::ios::binary | std::ios::trunc );
         sqlite::write_mysql_dump( dynamic_cast< sqlite::backend& >( *db ).handle(), file );
         file.close();
         std::string error;
         if( !file ) {
            r.failure = benchlog::error::kind::io;
            r.error = "cannot write " + options.mysql + " (disk full?)";
         }
         else if( !dump->rename_into_place( error ) ) {
            r.failure = benchlog::error::kind::io;
            r.error = error;
         }
      }
   }
   catch( const database_error& e ) {
      r.failure = benchlog::error::kind::io;
      r.error = r.target + ": " + e.what();
   }

   if( fresh && r.failure == std::nullopt ) {
      if( r.rejected() || r.summary.interrupted ) {
         r.left_as_it_was = true;
      }
      else if( std::string error; !fresh->rename_into_place( error ) ) {
         r.failure = benchlog::error::kind::io;
         r.error = error;
      }
      else {
         r.replaced = true;
      }
   }
   else if( fresh ) {
      r.left_as_it_was = true;
   }
   return r;
}

}  // namespace benchlog::storage
