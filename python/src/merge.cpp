// benchlog.merge(): `benchlog merge` through the same library call (storage::merge_into:
// the checks of the target, --replace, the file mode, the clean-up of an interrupted merge).
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <functional>

#include "benchlog/merge_into.hpp"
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
   py::list warnings;               // the diagnostics of severity "warning"
   std::size_t warning_count = 0;   // all the validator's warnings, also those not kept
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

// The progress callback of a merge: the caller's `progress` (if any) and Python's
// signal handlers (Ctrl-C: KeyboardInterrupt), run with the GIL at most every 50 ms.
// An exception stays set in the thread and stops the merge, as SIGINT stops the
// command: the whole logs are committed, the temporary files removed.
struct python_progress {
   py::object user;
   std::atomic< bool > stop{ false };
   std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();

   void operator()( std::size_t log, std::uint64_t done, std::uint64_t size )
   {
      const auto now = std::chrono::steady_clock::now();
      if( stop.load() || ( user.is_none() && now - last < std::chrono::milliseconds( 50 ) ) ) {
         return;
      }
      last = now;
      py::gil_scoped_acquire locked;
      if( PyErr_CheckSignals() != 0 ) {
         stop = true;   // the exception stays set
         return;
      }
      if( !user.is_none() ) {
         try {
            user( log, done, size );
         }
         catch( py::error_already_set& e ) {
            e.restore();
            stop = true;
         }
      }
   }
};

py_log_result log_result_of( const storage::log_result& l )
{
   py_log_result p;
   p.file = l.file;
   p.outcome = outcome_word( l.outcome );
   p.sha256 = l.sha256;
   p.experiment_id = l.experiment_id;
   p.runs = l.runs;
   p.progress_rows = l.progress_rows;
   p.progress_duplicates = l.progress_duplicates;
   p.diagnostics = to_python( l.diagnostics );
   for( std::size_t k = 0; k < l.diagnostics.size(); ++k ) {
      if( l.diagnostics[ k ].level == severity::warning ) {
         p.warnings.append( p.diagnostics[ k ] );
      }
   }
   p.warning_count = l.warnings;
   return p;
}

// A database input (benchlog::migrate) as a LogResult: merged, or rejected with why.
py_log_result log_result_of( const storage::database_input_result& d )
{
   py_log_result p;
   p.file = d.file;
   p.outcome = d.failure == storage::merge_failure::none ? "merged" : "rejected";
   p.runs = d.report.runs;
   p.progress_rows = d.report.progress;
   if( d.failure != storage::merge_failure::none ) {
      diagnostic e;
      e.level = severity::error;
      e.id = code::io_error;   // no code of its own: the message says why
      e.file = d.file;
      e.message = d.error;
      p.diagnostics = to_python( std::vector< diagnostic >{ e } );
   }
   return p;
}

}  // namespace

void bind_merge( py::module_& m )
{
   py::class_< py_log_result >( m, "LogResult", R"doc(What merge() did with one log.

file; outcome ("merged", "duplicate": already in the database, "rejected":
invalid or unreadable, nothing added, "not_merged": the merge stopped at a
database failure first); sha256; experiment_id; runs and progress_rows added;
progress_duplicates dropped as the reference drops them; diagnostics (why it
was rejected, or values stored differently from the log's text); warnings (the
diagnostics of severity "warning", a list like Report's); warning_count (all the
validator's warnings, also those not kept in diagnostics).)doc" )
      .def_readonly( "file", &py_log_result::file )
      .def_readonly( "outcome", &py_log_result::outcome )
      .def_readonly( "sha256", &py_log_result::sha256 )
      .def_readonly( "experiment_id", &py_log_result::experiment_id )
      .def_readonly( "runs", &py_log_result::runs )
      .def_readonly( "progress_rows", &py_log_result::progress_rows )
      .def_readonly( "progress_duplicates", &py_log_result::progress_duplicates )
      .def_readonly( "diagnostics", &py_log_result::diagnostics )
      .def_readonly( "warnings", &py_log_result::warnings )
      .def_readonly( "warning_count", &py_log_result::warning_count )
      .def( "__repr__", []( const py_log_result& r ) { return "<benchlog.LogResult " + r.file + ": " + r.outcome + ", " + plural( r.runs, "run" ) + ">"; } );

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
         return "<benchlog.MergeSummary " + s.database + ": " + std::to_string( s.merged ) + " merged (" + plural( s.runs, "run" ) + "), " + std::to_string( s.skipped ) + " skipped, " + std::to_string( s.rejected ) + " rejected>";
      } );

   m.def(
      "_merge",
      []( const py::handle& database, const py::list& paths, bool replace, bool allow_duplicates, unsigned jobs, std::size_t commit_every, const py::object& progress ) -> py::tuple {
         const std::string target = path_argument( database );
         std::vector< std::string > files;
         for( const auto& p : paths ) {
            files.push_back( path_argument( p ) );
         }
         if( commit_every == 0 ) {
            throw py::value_error( "commit_every is at least 1" );
         }
         storage::merge_into_options options;
         options.replace = replace;
         options.merge.allow_duplicates = allow_duplicates;
         options.merge.jobs = jobs;
         options.merge.commit_every = commit_every;
         python_progress watch;
         watch.user = progress;
         options.merge.stop = &watch.stop;
         storage::merge_into_result r;
         {
            py::gil_scoped_release unlocked;
            r = storage::merge_into( target, files, options, std::ref( watch ) );
         }
         if( PyErr_Occurred() != nullptr ) {
            throw py::error_already_set();   // KeyboardInterrupt, or the progress callback's exception
         }
         std::string refused;
         if( r.nothing_merged ) {
            switch( r.failure ) {
               case storage::merge_failure::usage:
                  throw py::value_error( r.error );
               case storage::merge_failure::io:
                  if( r.error_number != 0 ) {
                     throw os_error( r.error_number, r.error_file );   // OSError (FileNotFoundError, PermissionError, ...)
                  }
                  PyErr_SetString( PyExc_OSError, r.error.c_str() );
                  throw py::error_already_set();
               default:
                  refused = r.error;
            }
         }
         py_merge_summary s;
         s.database = r.target;
         for( const auto& l : r.summary.logs ) {
            s.logs.append( py::cast( log_result_of( l ) ) );
         }
         for( const auto& d : r.databases ) {
            s.logs.append( py::cast( log_result_of( d ) ) );
            s.merged += d.failure == storage::merge_failure::none ? 1 : 0;
            s.rejected += d.failure == storage::merge_failure::none ? 0 : 1;
            s.runs += d.report.runs;
         }
         s.merged += r.summary.merged;
         s.skipped = r.summary.duplicates;
         s.rejected += r.summary.rejected;
         s.runs += r.summary.runs;
         if( !r.nothing_merged && r.failure != storage::merge_failure::none ) {
            s.database_failed = true;
            s.database_error = r.summary.database_failed ? r.summary.database_error : r.error;
         }
         s.replaced = r.replaced;
         return py::make_tuple( s, refused );
      },
      py::arg( "database" ), py::arg( "paths" ), py::arg( "replace" ) = false, py::arg( "allow_duplicates" ) = false, py::arg( "jobs" ) = 0u, py::arg( "commit_every" ) = storage::merge_options{}.commit_every,
      py::arg( "progress" ) = py::none(),
      "(MergeSummary, refusal): storage::merge_into behind benchlog.merge(); progress(log, done, size) is called now and then." );
}

}  // namespace benchlog::python
