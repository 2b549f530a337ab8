// benchlog.merge(): the storage writer of `benchlog merge` (storage::merge_logs)
// over the same back ends, with the CLI's checks of the target and its --replace.
#include <pybind11/stl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <unistd.h>

#include "benchlog/backends.hpp"
#include "benchlog/migrate.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "bindings.hpp"

namespace benchlog::python {

namespace {

struct py_log_result {
   std::string file;
   std::string outcome;   // "merged", "duplicate", "rejected", "not_merged"
   std::string sha256;
   std::int64_t experiment_id = 0;
   std::uint64_t runs = 0;
   std::uint64_t progress_rows = 0;
   std::uint64_t progress_duplicates = 0;
   py::list diagnostics;
   std::size_t warnings = 0;
};

struct py_merge_summary {
   std::string database;
   py::list logs;
   std::size_t merged = 0;
   std::size_t skipped = 0;
   std::size_t rejected = 0;
   std::uint64_t runs = 0;
   bool database_failed = false;
   std::string database_error;
   bool replaced = false;   // replace=True and every log merged: the database is the new one
};

const char* outcome_word( storage::log_outcome o ) noexcept
{
   switch( o ) {
      case storage::log_outcome::merged:
         return "merged";
      case storage::log_outcome::duplicate:
         return "duplicate";
      case storage::log_outcome::rejected:
         return "rejected";
      case storage::log_outcome::not_merged:
         return "not_merged";
   }
   return "rejected";
}

void remove_database_files( const std::string& path )
{
   for( const char* suffix : { "", "-journal", "-wal", "-shm" } ) {
      ::unlink( ( path + suffix ).c_str() );
   }
}

// What `benchlog merge` refuses before it opens the target (commands/migrate.cpp,
// check_merge_target): a database in a layout that merging would misstamp.
std::string target_problem( const std::string& target )
{
   namespace mg = benchlog::migrate;
   if( !mg::is_sqlite_file( target ) ) {
      return {};
   }
   const mg::detected_layout d = mg::detect_file( target );
   switch( d.kind ) {
      case mg::layout::empty:
      case mg::layout::ompl_reference:
      case mg::layout::benchlog:
         return {};
      case mg::layout::unknown:
         return target + ": not a benchmark database layout that benchlog knows; nothing merged";
      case mg::layout::benchlog_newer:
         return target + ": written by a newer benchlog; nothing merged";
      default:
         return target + " has the layout " + mg::to_string( d.kind ) + " (" + mg::describe( d.kind ) + "); run 'benchlog migrate " + target + "' first (it keeps every run); nothing merged";
   }
}

struct merge_run {
   storage::merge_summary summary;
   std::string refused;   // the target's layout (nothing merged)
   bool replaced = false;
};

merge_run run_merge( const std::string& database, const std::vector< std::string >& files, bool replace, const storage::merge_options& options )
{
   merge_run out;
   const bool postgres = storage::is_postgres_target( database );
   if( !postgres ) {
      out.refused = target_problem( database );
      if( !out.refused.empty() ) {
         return out;
      }
   }
   std::string work = database;
   if( replace ) {
      const std::filesystem::path p( database );
      const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path( "." );
      work = ( dir / ( "." + p.filename().string() + ".benchlog-XXXXXX" ) ).string();
      const int fd = ::mkstemp( work.data() );
      if( fd < 0 ) {
         throw os_error( errno, dir.string() );   // OSError (FileNotFoundError, PermissionError, ...)
      }
      ::close( fd );
   }
   struct cleanup {
      std::string path;
      ~cleanup()
      {
         if( !path.empty() ) {
            remove_database_files( path );
         }
      }
   } temporary{ replace ? work : std::string() };

   try {
      const std::unique_ptr< storage::backend > backend = storage::open_backend( postgres ? database : work );
      backend->begin();
      backend->ensure_schema();
      backend->commit();
      out.summary = storage::merge_logs( *backend, files, options );
   }
   catch( const storage::database_error& e ) {
      out.summary.database_failed = true;
      out.summary.database_error = e.what();
   }
   if( replace && !out.summary.database_failed && out.summary.rejected == 0 ) {
      if( std::rename( work.c_str(), database.c_str() ) != 0 ) {
         out.summary.database_failed = true;
         out.summary.database_error = "cannot replace " + database + ": " + std::strerror( errno );
         return out;
      }
      const std::filesystem::path p( database );
      const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path( "." );
      if( const int fd = ::open( dir.c_str(), O_RDONLY | O_DIRECTORY ); fd >= 0 ) {
         ::fsync( fd );
         ::close( fd );
      }
      temporary.path.clear();
      out.replaced = true;
   }
   return out;
}

}  // namespace

void bind_merge( py::module_& m )
{
   py::class_< py_log_result >( m, "LogResult", R"doc(What merge() did with one log.

file; outcome ("merged", "duplicate": already in the database, "rejected":
invalid or unreadable, nothing added, "not_merged": the merge stopped at a
database failure first); sha256; experiment_id; runs and progress_rows added;
progress_duplicates dropped as the reference drops them; diagnostics (why it
was rejected, or values stored differently from the log's text); warnings.)doc" )
      .def_readonly( "file", &py_log_result::file )
      .def_readonly( "outcome", &py_log_result::outcome )
      .def_readonly( "sha256", &py_log_result::sha256 )
      .def_readonly( "experiment_id", &py_log_result::experiment_id )
      .def_readonly( "runs", &py_log_result::runs )
      .def_readonly( "progress_rows", &py_log_result::progress_rows )
      .def_readonly( "progress_duplicates", &py_log_result::progress_duplicates )
      .def_readonly( "diagnostics", &py_log_result::diagnostics )
      .def_readonly( "warnings", &py_log_result::warnings )
      .def( "__repr__", []( const py_log_result& r ) { return "<benchlog.LogResult " + r.file + ": " + r.outcome + ", " + std::to_string( r.runs ) + " runs>"; } );

   py::class_< py_merge_summary >( m, "MergeSummary", R"doc(What merge() did: merged, skipped (already in the database), rejected
(invalid logs: nothing of them added), runs added, and logs (a LogResult per
path, in the order given). replaced: replace=True and the new database is in place.)doc" )
      .def_readonly( "database", &py_merge_summary::database )
      .def_readonly( "logs", &py_merge_summary::logs )
      .def_readonly( "merged", &py_merge_summary::merged )
      .def_readonly( "skipped", &py_merge_summary::skipped )
      .def_readonly( "rejected", &py_merge_summary::rejected )
      .def_readonly( "runs", &py_merge_summary::runs )
      .def_readonly( "database_failed", &py_merge_summary::database_failed )
      .def_readonly( "database_error", &py_merge_summary::database_error )
      .def_readonly( "replaced", &py_merge_summary::replaced )
      .def( "__repr__", []( const py_merge_summary& s ) {
         return "<benchlog.MergeSummary " + s.database + ": " + std::to_string( s.merged ) + " merged (" + std::to_string( s.runs ) + " runs), " + std::to_string( s.skipped ) + " skipped, " + std::to_string( s.rejected ) + " rejected>";
      } );

   m.def(
      "_merge",
      []( const py::handle& database, const py::list& paths, bool replace, bool allow_duplicates, unsigned jobs, std::size_t commit_every ) -> py::tuple {
         const std::string target = path_argument( database );
         std::vector< std::string > files;
         for( const auto& p : paths ) {
            files.push_back( path_argument( p ) );
         }
         const bool postgres = storage::is_postgres_target( target );
         if( postgres && !storage::postgres_available() ) {
            throw py::value_error( storage::postgres_unavailable( target ).what() );
         }
         if( postgres && replace ) {
            throw py::value_error( "replace=True is for SQLite files" );
         }
         for( const auto& f : files ) {
            if( f != "-" && migrate::is_sqlite_file( f ) ) {
               throw py::value_error( f + " is an SQLite database: merge databases with `benchlog merge`" );
            }
         }
         storage::merge_options options;
         options.allow_duplicates = allow_duplicates;
         options.jobs = jobs;
         if( commit_every == 0 ) {
            throw py::value_error( "commit_every is at least 1" );
         }
         options.commit_every = commit_every;
         merge_run r;
         {
            py::gil_scoped_release unlocked;
            r = run_merge( target, files, replace, options );
         }
         py_merge_summary s;
         s.database = postgres ? storage::shown_target( target ) : target;
         for( const auto& l : r.summary.logs ) {
            py_log_result p;
            p.file = l.file;
            p.outcome = outcome_word( l.outcome );
            p.sha256 = l.sha256;
            p.experiment_id = l.experiment_id;
            p.runs = l.runs;
            p.progress_rows = l.progress_rows;
            p.progress_duplicates = l.progress_duplicates;
            p.diagnostics = to_python( l.diagnostics );
            p.warnings = l.warnings;
            s.logs.append( py::cast( std::move( p ) ) );
         }
         s.merged = r.summary.merged;
         s.skipped = r.summary.duplicates;
         s.rejected = r.summary.rejected;
         s.runs = r.summary.runs;
         s.database_failed = r.summary.database_failed;
         s.database_error = r.summary.database_error;
         s.replaced = r.replaced;
         return py::make_tuple( s, r.refused );
      },
      py::arg( "database" ), py::arg( "paths" ), py::arg( "replace" ) = false, py::arg( "allow_duplicates" ) = false, py::arg( "jobs" ) = 0u, py::arg( "commit_every" ) = storage::merge_options{}.commit_every,
      "(MergeSummary, refusal): the merge behind benchlog.merge()." );
}

}  // namespace benchlog::python
