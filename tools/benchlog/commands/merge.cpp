// benchlog merge -d DB [--replace] [--views] [--mysql FILE] [--allow-duplicates] [-j N] [--commit-every N] [--quiet] LOG...
// The replacement for ompl_benchmark_statistics: merges logs into its SQLite
// database, each log whole or not at all, a transaction per batch of logs
// (spec/database.md). The steps are storage::merge_into's (benchlog/merge_into.hpp),
// as Python's merge(): this file parses, draws the progress and prints.
#include <CLI/CLI.hpp>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <map>
#include <memory>
#include <ostream>

#include "benchlog/inputs.hpp"
#include "benchlog/merge_into.hpp"
#include "command.hpp"
#include "output.hpp"

namespace benchlog::cli {

namespace {

// A progress bar on stderr weighted by the logs' sizes, redrawn at most ten times a second
// (progress_bar.hpp counts whole files).
class merge_progress_bar {
public:
   merge_progress_bar( std::ostream& err, const std::vector< std::uint64_t >& sizes ) : m_err( err ), m_sizes( sizes )
   {
      for( const auto s : sizes ) {
         m_total += s;
      }
      m_start = std::chrono::steady_clock::now();
   }
   ~merge_progress_bar()
   {
      if( m_drawn ) {
         m_err << "\r\033[K" << std::flush;
      }
   }
   void update( std::size_t log, std::uint64_t done, std::uint64_t /*size*/ )
   {
      const auto now = std::chrono::steady_clock::now();
      // Only for work that lasts: nothing in the first half second.
      if( now - m_start < std::chrono::milliseconds( 500 ) || now - m_last < std::chrono::milliseconds( 100 ) || m_total == 0 ) {
         return;
      }
      m_last = now;
      std::uint64_t before = 0;
      for( std::size_t i = 0; i < log && i < m_sizes.size(); ++i ) {
         before += m_sizes[ i ];
      }
      const double fraction = std::min( 1.0, double( before + done ) / double( m_total ) );
      constexpr int width = 30;
      const int filled = int( fraction * width );
      m_err << "\rmerging [" << std::string( std::size_t( filled ), '=' ) << std::string( std::size_t( width - filled ), ' ' ) << "] " << int( fraction * 100 ) << "% log " << log + 1 << "/" << m_sizes.size() << std::flush;
      m_drawn = true;
   }

private:
   std::ostream& m_err;
   std::vector< std::uint64_t > m_sizes;
   std::uint64_t m_total = 0;
   std::chrono::steady_clock::time_point m_start;
   std::chrono::steady_clock::time_point m_last;
   bool m_drawn = false;
};

int merge_exit_code( const storage::merge_failure& f ) noexcept
{
   return f ? exit_code_for( *f ) : int( exit_ok );
}

void print_database_input( const storage::merge_into_result& result, const storage::database_input_result& d, bool quiet, std::ostream& out, std::ostream& err )
{
   namespace m = benchlog::migrate;
   if( d.failure != std::nullopt ) {
      err << "benchlog merge: error: " << d.error << '\n';
      return;
   }
   if( quiet ) {
      return;
   }
   const m::merge_report& r = d.report;
   if( r.migration.changed() ) {
      std::string steps;
      for( const auto& s : r.migration.steps ) {
         steps += ( steps.empty() ? "" : ", " ) + std::to_string( s.number );
      }
      err << d.file << ": note: a copy of it was migrated from the layout " << m::to_string( r.migration.before.kind ) << " first (steps " << steps << "); the file itself is unchanged\n";
   }
   for( const auto& n : r.notes ) {
      err << d.file << ": note: " << n << '\n';
   }
   out << result.target << ": database " << d.file << " merged (" << r.experiments << " experiments, " << r.runs << " runs, " << r.progress << " progress rows";
   if( r.duplicate_experiments > 0 ) {
      out << ", " << r.duplicate_experiments << " experiments skipped (already in the target)";
   }
   if( !r.columns_added.empty() ) {
      out << ", " << r.columns_added.size() << " columns added";
   }
   out << ")\n";
}

// The exit code of the logs: 3 for a log that cannot be read, 1 for an invalid one.
int print_merge_logs( const storage::merge_summary& summary, bool quiet, std::ostream& err )
{
   int status = exit_ok;
   for( const auto& r : summary.logs ) {
      switch( r.outcome ) {
         case storage::log_outcome::merged:
            if( !quiet ) {
               for( const auto& d : r.diagnostics ) {
                  err << format_text( d );
               }
               if( r.progress_duplicates > 0 ) {
                  err << r.file << ": note: " << r.progress_duplicates << " progress samples repeat the time of an earlier sample of their run and were dropped, as ompl_benchmark_statistics does\n";
               }
            }
            break;
         case storage::log_outcome::duplicate:
            if( !quiet ) {
               err << r.file << ": note: already in the database (same SHA-256), skipped; --allow-duplicates merges it again\n";
            }
            break;
         case storage::log_outcome::rejected:
            if( const diagnostic* d = r.first_error() ) {
               err << format_text( *d );
            }
            status = std::max( status, r.first_error() != nullptr ? exit_code_for( *r.first_error() ) : int( exit_invalid ) );
            err << r.file << ": error: log rejected, nothing of it was added\n";
            break;
         case storage::log_outcome::not_merged:
            if( !summary.interrupted ) {
               err << r.file << ": error: not merged, the merge stopped at a database failure\n";
            }
            break;
      }
   }
   return status;
}

int run_merge( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Merge benchmark logs into the SQLite database of ompl_benchmark_statistics (Planner Arena reads it). "
                 "Each log is merged whole or not at all: a log that is invalid or breaks off adds nothing.",
                 "benchlog merge" );
   std::string database;
   std::vector< std::string > files;
   storage::merge_into_options options;
   bool quiet = false;
   app.add_option( "-d,--database", database, "the database file (created if missing), or a PostgreSQL database: postgresql://..., pg:... (spec/database.md)" )->required();
   app.add_option( "LOG", files, "log files ('-' for standard input; a directory stands for its *.log files, sorted by name), or SQLite databases to merge whole (benchlog::migrate)" );
   app.add_flag( "--replace", options.replace, "build a new database from the logs and put it in place of DB only if every log merged" );
   app.add_flag( "--views", options.views, "recreate the views bestPlannerConfigsPerExperiment and bestPlannerConfigs (done after every merge anyway)" );
   app.add_option( "--mysql", options.mysql, "also write the database as a MySQL dump to FILE (ompl_benchmark_statistics -m); checked to be writable before anything is merged" );
   app.add_flag( "--allow-duplicates", options.merge.allow_duplicates, "merge a log even if the same content was merged before" );
   app.add_option( "-j,--jobs", options.merge.jobs, "parser threads besides the writer (default: one per core but the writer's)" )->check( CLI::Range( 1u, 256u ) );
   app.add_option( "--commit-every", options.merge.commit_every, "commit after N logs at the latest (and at least once a second); each log stays whole or absent, a crash loses the logs since the last commit; 1: a transaction per log" )->check( CLI::Range( std::size_t( 1 ), std::size_t( 1000000 ) ) );
   app.add_flag( "-q,--quiet", quiet, "print errors only: no summary, notes, warnings or progress" );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   if( files.empty() && !options.views && options.mysql.empty() ) {
      err << "benchlog merge: error: no log given (and neither --views nor --mysql)\nRun 'benchlog merge --help' for usage.\n";
      return exit_usage;
   }
   if( std::count( files.begin(), files.end(), "-" ) > 1 ) {
      err << "benchlog merge: error: standard input ('-') can be given once\n";
      return exit_usage;
   }
   // Directories: their *.log files (benchlog/inputs.hpp), said on stderr.
   const expanded_inputs inputs = input_files( files );
   for( const auto& note : inputs.notes ) {
      if( !quiet ) {
         err << note << '\n';
      }
   }
   for( const auto& e : inputs.errors ) {
      err << "benchlog merge: error: " << e << '\n';
   }
   if( !inputs.errors.empty() ) {
      return exit_io;
   }
   files = inputs.files;

   std::vector< std::uint64_t > sizes;
   for( const auto& f : files ) {
      struct stat st{};
      sizes.push_back( f != "-" && ::stat( f.c_str(), &st ) == 0 && S_ISREG( st.st_mode ) ? std::uint64_t( st.st_size ) : 0 );
   }
   std::unique_ptr< merge_progress_bar > bar;
   if( !quiet && is_terminal( err ) ) {
      bar = std::make_unique< merge_progress_bar >( err, sizes );
   }
   storage::progress_callback progress;
   if( bar ) {
      progress = [ &bar ]( std::size_t log, std::uint64_t done, std::uint64_t size ) { bar->update( log, done, size ); };
   }
   // SIGINT: the merge stops at its next step, commits the whole logs and says so; the
   // temporary files go (a second SIGINT removes them at once and ends the process).
   stop_on_interrupt interrupt;
   options.merge.stop = &interrupt.flag();
   std::map< std::string, std::unique_ptr< removed_on_interrupt > > guards;
   options.temporary = [ &guards ]( const std::string& path, bool sqlite, bool created ) {
      if( created ) {
         guards[ path ] = std::make_unique< removed_on_interrupt >( path, sqlite );
      }
      else {
         guards.erase( path );   // removed or renamed into place
      }
   };

   const storage::merge_into_result result = storage::merge_into( database, files, options, progress );
   bar.reset();
   if( result.nothing_merged ) {
      err << "benchlog merge: error: " << result.error << '\n';
      return merge_exit_code( result.failure );
   }
   for( const auto& d : result.databases ) {
      print_database_input( result, d, quiet, out, err );
   }
   const int logs_status = print_merge_logs( result.summary, quiet, err );
   int database_status = exit_ok;
   for( const auto& d : result.databases ) {
      database_status = std::max( database_status, merge_exit_code( d.failure ) );
   }
   if( result.summary.interrupted ) {
      err << "benchlog merge: interrupted: ";
      if( options.replace ) {
         err << "nothing merged, " << result.target << " left as it was (--replace)\n";
      }
      else {
         const std::size_t logs = result.summary.logs.size();
         err << result.committed() << " of " << logs << ( logs == 1 ? " log" : " logs" ) << " committed, the rest not merged\n";
      }
      return 128 + ( interrupt.signal() != 0 ? interrupt.signal() : SIGINT );
   }
   if( result.failure != std::nullopt ) {
      err << "benchlog merge: error: " << result.error << '\n';
      return merge_exit_code( result.failure );
   }
   if( result.left_as_it_was ) {
      err << "benchlog merge: error: " << database << " left as it was (--replace needs every log to merge)\n";
      return std::max( { int( exit_invalid ), logs_status, database_status } );
   }
   if( !quiet && !files.empty() ) {
      const storage::merge_summary& summary = result.summary;
      out << result.target << ": " << summary.merged << ( summary.merged == 1 ? " log" : " logs" ) << " merged (" << summary.runs << " runs)";
      if( summary.duplicates > 0 ) {
         out << ", " << summary.duplicates << " skipped (already merged)";
      }
      if( summary.rejected > 0 ) {
         out << ", " << summary.rejected << " rejected";
      }
      out << '\n';
   }
   return std::max( database_status, logs_status );
}

}  // namespace

BENCHLOG_COMMAND( "merge", "merge logs into the SQLite database of ompl_benchmark_statistics", run_merge );

}  // namespace benchlog::cli
