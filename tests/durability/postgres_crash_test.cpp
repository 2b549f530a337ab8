// The PostgreSQL server dies under concurrent writers (issue 25): three `benchlog
// merge` processes write into one postgresql:// database; at a moment drawn by the
// seed the server is killed (SIGKILL to the postmaster and every backend) or stopped
// with `pg_ctl stop -m immediate`; it is restarted (crash recovery) and the writers
// are run again. Then:
//   - right after the restart, every log is in the database wholly or not at all
//     (its experiment has the runs of the uncrashed result) and, for each writer, what
//     its exit code and messages said holds: exit 0, all its logs are there; otherwise
//     an error, and every log it did not name as "not merged" is there;
//   - after the re-runs, the database (exported to SQLite, compared as a set of runs
//     with their experiment, planner and progress) equals the uncrashed result.
// The throwaway cluster runs with fsync=off (tests/database/postgres/cluster.sh): a killed
// server loses nothing the kernel has, so this is a server crash, not a power cut.
// Skipped where no PostgreSQL server binaries exist (CI has them).
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "crash_sweep.hpp"
#include "pg_support.hpp"
#include "sqlite_sweep.hpp"

namespace {

namespace fs = std::filesystem;
namespace pg = benchlog::test::pg;
namespace t = benchlog::test;

constexpr int writers = 3;
constexpr int logs_per_writer = 5;

// The corpus logs, the largest left out (a round must stay short), dealt to the writers.
std::vector< std::vector< std::string > > writer_logs()
{
   auto all = t::files_in( t::shared_dir() / "corpus" / "public", ".log" );
   std::sort( all.begin(), all.end(), []( const fs::path& a, const fs::path& b ) { return fs::file_size( a ) < fs::file_size( b ); } );
   std::vector< std::vector< std::string > > out( writers );
   for( std::size_t i = 0; i < all.size() && i < std::size_t( writers * logs_per_writer ); ++i ) {
      out[ i % writers ].push_back( all[ i ].string() );
   }
   return out;
}

std::vector< std::string > merge_args( const std::string& uri, int writer, const std::vector< std::string >& logs )
{
   // Writer 0 commits every log, the others at the default.
   std::vector< std::string > a{ "merge", "-d", uri };
   if( writer == 0 ) {
      a.insert( a.end(), { "--commit-every", "1" } );
   }
   a.insert( a.end(), logs.begin(), logs.end() );
   return a;
}

struct writer_result {
   int status = -1;
   std::string err;
};

std::vector< writer_result > run_writers( const std::string& uri, const fs::path& dir, const std::vector< std::vector< std::string > >& logs,
                                          const std::function< void() >& meanwhile )
{
   std::vector< pid_t > pids;
   for( int w = 0; w < writers; ++w ) {
      pids.push_back( pg::spawn( merge_args( uri, w, logs[ std::size_t( w ) ] ), dir / ( "w" + std::to_string( w ) + ".out" ), dir / ( "w" + std::to_string( w ) + ".err" ) ) );
   }
   meanwhile();
   // A writer that does not finish within two minutes hangs: killed, reported.
   const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes( 2 );
   std::vector< writer_result > out;
   for( int w = 0; w < writers; ++w ) {
      writer_result r;
      const pid_t pid = pids[ std::size_t( w ) ];
      int status = 0;
      while( pid > 0 && ::waitpid( pid, &status, WNOHANG ) == 0 ) {
         if( std::chrono::steady_clock::now() > deadline ) {
            ::kill( pid, SIGKILL );
            ::waitpid( pid, &status, 0 );
            ADD_FAILURE() << "writer " << w << " hung (killed after two minutes)";
            break;
         }
         std::this_thread::sleep_for( std::chrono::milliseconds( 5 ) );
      }
      r.status = pid > 0 && WIFEXITED( status ) ? WEXITSTATUS( status ) : -1;
      r.err = pg::read_file( dir / ( "w" + std::to_string( w ) + ".err" ) );
      out.push_back( r );
   }
   return out;
}

// Kills every process of the server with SIGKILL, as a crash of the server would:
// those whose working directory is its data folder (the postmaster and every child,
// also one forked while the others were being killed), until none is left.
void kill_server( const std::string& socket )
{
   const fs::path data = fs::path( socket ) / "data";
   for( int round = 0; round < 200; ++round ) {
      int found = 0;
      for( const auto& e : fs::directory_iterator( "/proc" ) ) {
         const std::string name = e.path().filename().string();
         std::error_code ec;
         if( name.find_first_not_of( "0123456789" ) == std::string::npos && fs::read_symlink( e.path() / "cwd", ec ) == data ) {
            ::kill( pid_t( std::stol( name ) ), SIGKILL );
            ++found;
         }
      }
      if( found == 0 ) {
         break;
      }
      std::this_thread::sleep_for( std::chrono::milliseconds( 10 ) );
   }
   // Dead but not yet reaped (a zombie's pid still answers kill 0, and pg_ctl would
   // wait for it to shut down): wait until init has reaped the postmaster.
   std::ifstream in( data / "postmaster.pid" );
   long main = 0;
   in >> main;
   for( int i = 0; i < 3000 && main > 1 && ::kill( pid_t( main ), 0 ) == 0; ++i ) {
      std::this_thread::sleep_for( std::chrono::milliseconds( 10 ) );
   }
}

void stop_immediately( const std::string& socket )
{
   std::string bin;
   for( const auto& d : fs::directory_iterator( "/usr/lib/postgresql" ) ) {
      if( fs::exists( d.path() / "bin" / "pg_ctl" ) ) {
         bin = ( d.path() / "bin" / "pg_ctl" ).string();
      }
   }
   std::vector< std::string > argv = { bin, "-D", socket + "/data", "-m", "immediate", "-w", "stop" };
   if( ::geteuid() == 0 ) {
      argv.insert( argv.begin(), { "runuser", "-u", "postgres", "--" } );
   }
   const auto r = t::run( argv );
   EXPECT_EQ( r.status, 0 ) << r.out << r.err;
}

// Run counts per log file (by benchlog_logs), and the runs as a set.
std::map< std::string, long long > runs_per_log( const fs::path& db )
{
   std::map< std::string, long long > out;
   if( !fs::exists( db ) ) {
      return out;
   }
   pg::sqlite_file f( db );
   for( const auto& r : f.rows( "SELECT l.file, (SELECT count(*) FROM runs WHERE experimentid = l.experimentid) FROM benchlog_logs l" ) ) {
      out[ r[ 0 ].substr( 5 ) ] = std::stoll( r[ 1 ].substr( 8 ) );
   }
   return out;
}

// The database as SQLite; `may_be_empty`: a crash before any writer made the tables
// leaves a database that is not a benchmark database yet (then no file).
fs::path exported( const std::string& uri, const fs::path& file, bool may_be_empty = false )
{
   fs::remove( file );
   const auto e = pg::run( { "export", uri, "--to", "sqlite", "-o", file.string() } );
   if( !( may_be_empty && e.err.find( "no table experiments" ) != std::string::npos ) ) {
      EXPECT_EQ( e.status, 0 ) << e.err;
   }
   return file;
}

}  // namespace

TEST( postgres_crash, server_killed_under_concurrent_writers )
{
   if( !t::have_shared_corpus() ) {
      GTEST_SKIP() << "no ../shared/corpus";
   }
   std::string why;
   auto own = pg::cluster::start_private( why );
   if( !own ) {
      GTEST_SKIP() << why;
   }
   const std::uint64_t seed = t::sweep_seed();
   std::mt19937_64 rng( seed );
   const pg::temp_dir dir( "benchlog-pgtest-durability-crash" );
   const auto logs = writer_logs();

   // The uncrashed result, and how long the writers take together.
   const std::string reference_uri = own->create_database( "reference" );
   const auto started = std::chrono::steady_clock::now();
   for( const auto& r : run_writers( reference_uri, dir, logs, [] {} ) ) {
      ASSERT_EQ( r.status, 0 ) << r.err;
   }
   const auto took = std::chrono::duration_cast< std::chrono::milliseconds >( std::chrono::steady_clock::now() - started );
   const fs::path reference = exported( reference_uri, dir / "reference.db" );
   const auto reference_runs = runs_per_log( reference );
   const auto reference_set = pg::runs_as_set( reference );
   ASSERT_EQ( reference_runs.size(), std::size_t( writers * logs_per_writer ) );

   const int rounds = t::full_sweep() ? 10 : t::under_address_sanitizer ? 1 : 2;
   int interrupted = 0;
   for( int round = 0; round < 2 * rounds; ++round ) {
      const bool sigkill = round % 2 == 0;
      const std::string name = "crashed" + std::to_string( round );
      const std::string uri = own->create_database( name );
      const auto delay = std::chrono::milliseconds( 1 + long( rng() % std::uint64_t( std::max< long long >( 2, took.count() ) ) ) );
      const std::string what = std::string( sigkill ? "SIGKILL" : "pg_ctl stop -m immediate" ) + " after " + std::to_string( delay.count() ) + " ms of " +
                               std::to_string( took.count() ) + " (BENCHLOG_DURABILITY_SEED=" + std::to_string( seed ) + ", round " + std::to_string( round ) + ")";
      const auto results = run_writers( uri, dir, logs, [ & ] {
         std::this_thread::sleep_for( delay );
         if( sigkill ) {
            kill_server( own->socket() );
         }
         else {
            stop_immediately( own->socket() );
         }
      } );
      if( !own->restart() ) {
         FAIL() << what << ": the server does not restart\n" << own->errors() << pg::read_file( own->socket() + "/server.log" ).substr( 0, 4000 );
      }
      const fs::path after = exported( uri, dir / "after.db", true );
      const auto present = runs_per_log( after );
      for( const auto& [ file, runs ] : present ) {
         EXPECT_EQ( runs, reference_runs.at( file ) ) << what << ": " << file << " is there in part";
      }
      for( int w = 0; w < writers; ++w ) {
         const auto& r = results[ std::size_t( w ) ];
         interrupted += r.status != 0 ? 1 : 0;
         if( r.status == 0 ) {
            for( const auto& log : logs[ std::size_t( w ) ] ) {
               EXPECT_EQ( present.count( log ), 1u ) << what << ": writer " << w << " exited 0 but " << log << " is missing";
            }
            continue;
         }
         EXPECT_EQ( r.status, 3 ) << what << ": writer " << w << "\n" << r.err;
         EXPECT_NE( r.err.find( "error" ), std::string::npos ) << what << ": writer " << w << " failed without a message";
         // A failure inside the merge lists the logs it did not merge (the others are
         // in); one before it (no connection) claims none.
         const bool listed = r.err.find( ": error: not merged" ) != std::string::npos;
         for( const auto& log : logs[ std::size_t( w ) ] ) {
            if( listed && r.err.find( log + ": error: not merged" ) == std::string::npos ) {
               EXPECT_EQ( present.count( log ), 1u ) << what << ": writer " << w << " did not name " << log << " as not merged, yet it is missing\n" << r.err;
            }
         }
      }
      // Again, without a crash: the uncrashed result.
      for( const auto& r : run_writers( uri, dir, logs, [] {} ) ) {
         EXPECT_EQ( r.status, 0 ) << what << ": re-run\n" << r.err;
      }
      EXPECT_EQ( pg::runs_as_set( exported( uri, dir / "again.db" ) ), reference_set ) << what << ": the re-run differs from the uncrashed result";
      std::cout << "[durability] PostgreSQL " << what << ": " << present.size() << " of " << reference_runs.size() << " logs there after the restart, exit codes";
      for( const auto& r : results ) {
         std::cout << " " << r.status;
      }
      for( const auto& r : results ) {
         if( r.status != 0 ) {
            const std::size_t at = r.err.rfind( "benchlog merge: error:" );
            std::cout << "\n   exit " << r.status << ": " << ( at == std::string::npos ? r.err.substr( 0, 200 ) : r.err.substr( at, std::min< std::size_t >( 200, r.err.find( '\n', at ) - at ) ) );
         }
      }
      std::cout << std::endl;   // before the next fork
   }
   std::cout << "[durability] PostgreSQL: " << 2 * rounds << " server crashes under " << writers << " writers, " << interrupted << " writer runs interrupted, seed " << seed << "\n";
}

// export --to sqlite from PostgreSQL under power cuts, over an existing file: the
// target is the old database or the whole export (sqlite_sweep.hpp's checks).
TEST( postgres_crash, export_to_sqlite_under_power_cuts )
{
   BENCHLOG_NEED_SIMULATOR();
   std::string why;
   auto own = pg::cluster::start_private( why );
   if( !own ) {
      GTEST_SKIP() << why;
   }
   const std::string uri = own->create_database( "source" );
   const auto logs = writer_logs();
   ASSERT_EQ( pg::run( merge_args( uri, 1, logs[ 0 ] ) ).status, 0 );
   t::durability_scratch base;
   const fs::path old = base / "old.db";
   ASSERT_EQ( pg::run( { "merge", "-q", "-d", old.string(), logs[ 1 ][ 0 ] } ).status, 0 );
   t::sweep( { "export --to sqlite from PostgreSQL", [ old ]( const fs::path& d ) { fs::copy_file( old, d / "target.db" ); },
               [ uri ]( const fs::path& d ) { return t::benchlog_command( { "export", uri, "--to", "sqlite", "-o", ( d / "target.db" ).string() } ); }, {}, 12 } );
}
