// benchlog merge -d DB [--replace] [--views] [--mysql FILE] [--allow-duplicates] [-j N] [--commit-every N] [--quiet] LOG...
// The replacement for ompl_benchmark_statistics: merges logs into its SQLite
// database, each log whole or not at all, a transaction per batch of logs
// (spec/database.md).
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <ostream>

#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "command.hpp"
#include "output.hpp"
#include "benchlog/backends.hpp"
#include "postgres_cli.hpp"

namespace benchlog::cli {

// benchlog::migrate (commands/migrate.cpp): SQLite inputs are databases, merged whole.
std::vector< std::string > take_database_inputs( std::vector< std::string >& inputs );
int check_merge_target( const std::string& target, const std::vector< std::string >& databases, std::ostream& err );
int merge_database_inputs( const std::string& target, const std::vector< std::string >& sources, bool allow_duplicates, bool quiet, std::ostream& out, std::ostream& err );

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

void remove_database_files( const std::string& path )
{
   for( const char* suffix : { "", "-journal", "-wal", "-shm" } ) {
      ::unlink( ( path + suffix ).c_str() );
   }
}

// The new database of --replace: a fresh file beside the target.
std::string temporary_beside( const std::string& target, std::string& error )
{
   const std::filesystem::path p( target );
   const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path( "." );
   std::string pattern = ( dir / ( "." + p.filename().string() + ".benchlog-XXXXXX" ) ).string();
   const int fd = ::mkstemp( pattern.data() );
   if( fd < 0 ) {
      error = "cannot create a file in " + dir.string() + ": " + std::strerror( errno );
      return {};
   }
   // The replaced database keeps its mode (a new one: 0666 less the umask).
   ::fchmod( fd, mode_t( mode_for( target ) ) );
   ::close( fd );
   return pattern;
}

bool durable_rename( const std::string& from, const std::string& to, std::string& error )
{
   if( std::rename( from.c_str(), to.c_str() ) != 0 ) {
      error = "cannot replace " + to + ": " + std::strerror( errno );
      return false;
   }
   const std::filesystem::path p( to );
   const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path( "." );
   if( const int fd = ::open( dir.c_str(), O_RDONLY | O_DIRECTORY ); fd >= 0 ) {
      ::fsync( fd );
      ::close( fd );
   }
   return true;
}

int run_merge( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Merge benchmark logs into the SQLite database of ompl_benchmark_statistics (Planner Arena reads it). "
                 "Each log is merged whole or not at all: a log that is invalid or breaks off adds nothing.",
                 "benchlog merge" );
   std::string database;
   std::vector< std::string > files;
   bool replace = false;
   bool views = false;
   std::string mysql;
   bool allow_duplicates = false;
   unsigned jobs = 0;
   std::size_t commit_every = storage::merge_options{}.commit_every;
   bool quiet = false;
   app.add_option( "-d,--database", database, "the database file (created if missing), or a PostgreSQL database: postgresql://..., pg:... (spec/database.md)" )->required();
   app.add_option( "LOG", files, "log files ('-' for standard input), or SQLite databases to merge whole (benchlog::migrate)" );
   app.add_flag( "--replace", replace, "build a new database from the logs and put it in place of DB only if every log merged" );
   app.add_flag( "--views", views, "recreate the views bestPlannerConfigsPerExperiment and bestPlannerConfigs (done after every merge anyway)" );
   app.add_option( "--mysql", mysql, "also write the database as a MySQL dump to FILE (ompl_benchmark_statistics -m)" );
   app.add_flag( "--allow-duplicates", allow_duplicates, "merge a log even if the same content was merged before" );
   app.add_option( "-j,--jobs", jobs, "parser threads besides the writer (default: one per core but the writer's)" )->check( CLI::Range( 1u, 256u ) );
   app.add_option( "--commit-every", commit_every, "commit after N logs at the latest (and at least once a second); each log stays whole or absent, a crash loses the logs since the last commit; 1: a transaction per log" )->check( CLI::Range( std::size_t( 1 ), std::size_t( 1000000 ) ) );
   app.add_flag( "-q,--quiet", quiet, "print errors only: no summary, notes, warnings or progress" );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   if( files.empty() && !views && mysql.empty() ) {
      err << "benchlog merge: error: no log given (and neither --views nor --mysql)\nRun 'benchlog merge --help' for usage.\n";
      return exit_usage;
   }
   if( std::count( files.begin(), files.end(), "-" ) > 1 ) {
      err << "benchlog merge: error: standard input ('-') can be given once\n";
      return exit_usage;
   }
   // benchlog::migrate: database inputs are merged after the logs; a target in an old layout is refused.
   const std::vector< std::string > databases = take_database_inputs( files );
   if( const int status = check_merge_target( database, databases, err ); status != exit_ok ) {
      return status;
   }

   // PostgreSQL (benchlog/backends.hpp): the same writer over the other back end.
   const bool postgres = storage::is_postgres_target( database );
   if( postgres && ( replace || !mysql.empty() ) ) {
      err << "benchlog merge: error: --replace and --mysql are for SQLite files; export a PostgreSQL database with benchlog export --to sqlite\n";
      return exit_usage;
   }
   if( postgres && !storage::postgres_available() ) {
      return postgres_unavailable( "merge", database, err );
   }
   const std::string shown = postgres ? storage::shown_target( database ) : database;

   std::string work = database;
   if( replace ) {
      std::string error;
      work = temporary_beside( database, error );
      if( work.empty() ) {
         err << "benchlog merge: error: " << error << '\n';
         return exit_io;
      }
   }
   // --replace: the temporary database goes away unless it is renamed into place.
   struct cleanup {
      std::string path;
      ~cleanup()
      {
         if( !path.empty() ) {
            remove_database_files( path );
         }
      }
   } temporary{ replace ? work : std::string() };
   std::optional< cli::removed_on_interrupt > removed_if_interrupted;
   if( replace ) {
      removed_if_interrupted.emplace( work, true );
   }

   std::vector< std::uint64_t > sizes;
   for( const auto& f : files ) {
      struct stat st{};
      sizes.push_back( f != "-" && ::stat( f.c_str(), &st ) == 0 && S_ISREG( st.st_mode ) ? std::uint64_t( st.st_size ) : 0 );
   }

   storage::merge_summary summary;
   int database_status = exit_ok;   // benchlog::migrate
   try {
      const std::unique_ptr< storage::backend > backend = storage::open_backend( postgres ? database : work );
      storage::backend& db = *backend;
      // The file is a database from the start, even if no log merges.
      db.begin();
      db.ensure_schema();
      db.commit();

      storage::merge_options options;
      options.allow_duplicates = allow_duplicates;
      options.jobs = jobs;
      options.commit_every = commit_every;
      std::unique_ptr< merge_progress_bar > bar;
      if( !quiet && is_terminal( err ) ) {
         bar = std::make_unique< merge_progress_bar >( err, sizes );
      }
      storage::progress_callback progress;
      if( bar ) {
         progress = [ &bar ]( std::size_t log, std::uint64_t done, std::uint64_t size ) { bar->update( log, done, size ); };
      }
      summary = storage::merge_logs( db, files, options, progress );
      if( !summary.database_failed ) {   // benchlog::migrate: the database inputs, one transaction each
         database_status = merge_database_inputs( work, databases, allow_duplicates, quiet, out, err );
      }
      bar.reset();
      if( views && !summary.database_failed && summary.merged == 0 ) {
         db.update_views();
      }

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
               err << r.file << ": error: log rejected, nothing of it was added\n";
               break;
            case storage::log_outcome::not_merged:
               err << r.file << ": error: not merged, the merge stopped at a database failure\n";
               break;
         }
      }
      if( summary.database_failed ) {
         err << "benchlog merge: error: " << shown << ": " << summary.database_error << '\n';
         return exit_io;
      }
      if( !mysql.empty() ) {
         atomic_output dump( mysql, out );
         if( !dump.ok() ) {
            err << "benchlog merge: error: " << dump.error() << '\n';
            return exit_io;
         }
         sqlite::write_mysql_dump( dynamic_cast< sqlite::backend& >( db ).handle(), dump.stream() );
         if( !dump.commit() ) {
            err << "benchlog merge: error: " << dump.error() << '\n';
            return exit_io;
         }
      }
   }
   catch( const storage::database_error& e ) {
      err << "benchlog merge: error: " << shown << ": " << e.what() << '\n';
      return exit_io;
   }

   if( replace ) {
      if( summary.rejected > 0 || database_status != exit_ok ) {
         err << "benchlog merge: error: " << database << " left as it was (--replace needs every log to merge)\n";
         return exit_invalid;
      }
      std::string error;
      if( !durable_rename( work, database, error ) ) {
         err << "benchlog merge: error: " << error << '\n';
         return exit_io;
      }
      temporary.path.clear();
   }
   if( !quiet && !files.empty() ) {
      out << shown << ": " << summary.merged << ( summary.merged == 1 ? " log" : " logs" ) << " merged (" << summary.runs << " runs)";
      if( summary.duplicates > 0 ) {
         out << ", " << summary.duplicates << " skipped (already merged)";
      }
      if( summary.rejected > 0 ) {
         out << ", " << summary.rejected << " rejected";
      }
      out << '\n';
   }
   return std::max( database_status, summary.rejected > 0 ? int( exit_invalid ) : int( exit_ok ) );
}

}  // namespace

BENCHLOG_COMMAND( "merge", "merge logs into the SQLite database of ompl_benchmark_statistics", run_merge );

}  // namespace benchlog::cli
