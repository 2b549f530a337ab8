// Power cuts during the commands that write a SQLite database (issue 25): merge into
// a new and an existing database with three group-commit settings, merge --replace,
// merge of databases, migrate, and Python's benchlog.merge(). Each runs once without
// a crash under the simulator (crash_preload.cpp), which numbers its I/O events and
// copies the database at every commit; then again for each crash point swept, from
// the same start. After the "reboot" (a new connection that rolls a hot journal back):
//   - PRAGMA integrity_check is ok;
//   - the database equals, table by table, the start or one of the commits of the run
//     without a crash (so every log is in it wholly or not at all: runs, progress,
//     planners, its benchlog_logs row), and none older than the last commit that had
//     finished before the crash point (what finished is never lost: SQLite's commit
//     returned, or the command had renamed the new file and synced the directory);
//   - at the crash point after the exit (the command had printed its summary): the
//     final database;
//   - running the same command again gives a database equal to the uncrashed one.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "crash_sweep.hpp"
#include "fault_sweep.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
namespace t = benchlog::test;

struct scratch : t::temporary_folder {
   scratch() : temporary_folder( "benchlog-durability", where::memory ) {}
};

// Four small corpus logs (4 to 10 KB), in a fixed order.
std::vector< std::string > corpus_logs()
{
   const fs::path dir = t::shared_dir() / "corpus" / "public";
   std::vector< std::string > out;
   for( const char* name : { "benninge__moveit_benchmarks__old__old_no_h_saving__old__pr2_industrial_test.1.log",
                             "benninge__moveit_benchmarks__PR2__tunnel__weights_1_10__run1__pr2_tunnel.1.log",
                             "nlspector__comp450_project4__logs__ompl_6fb1d34f6fb5_2023-11-05_02_58_59.log",
                             "benninge__moveit_benchmarks__PR2__bookshelves__weights_1_10__run1__pr2_bookshelves.1.log" } ) {
      out.push_back( ( dir / name ).string() );
   }
   return out;
}

struct scenario {
   std::string name;
   std::function< void( const fs::path& dir ) > setup;                        // the start, in the watched folder
   std::function< std::vector< std::string >( const fs::path& dir ) > command;   // target: dir/target.db
   std::vector< std::string > env;
   std::size_t sample = 12;
};

std::vector< std::string > benchlog_command( std::vector< std::string > args )
{
   args.insert( args.begin(), t::benchlog_exe().string() );
   return args;
}

bool empty_schema( const t::state& s )
{
   return s.exists && s.rows.empty();
}

void sweep( const scenario& sc )
{
   const std::uint64_t seed = t::sweep_seed();
   scratch root;
   auto fresh = [ & ]( const std::string& name ) {
      const fs::path d = root / name;
      fs::remove_all( d );
      fs::create_directory( d );
      sc.setup( d );
      return d;
   };
   const t::state initial = t::read_state( fresh( "initial" ) / "target.db" );

   // The run without a crash.
   const fs::path traced = fresh( "traced" );
   const fs::path trace_file = root / "trace";
   const int traced_code = t::run_process( sc.command( traced ), t::joined( t::crash_env( traced, 0, "drop", seed, trace_file, traced / "target.db" ), sc.env ), root / "traced.out" );
   ASSERT_EQ( traced_code, 0 ) << t::slurp( root / "traced.out" );
   const t::trace tr = t::read_trace( trace_file );
   const t::state final_state = t::read_state( traced / "target.db" );
   ASSERT_EQ( final_state.integrity, "ok" );
   std::map< int, t::state > checkpoints{ { 0, initial } };
   for( const auto& [ j, at ] : tr.taken ) {
      checkpoints[ j ] = t::read_state( trace_file.string() + "." + std::to_string( j ) );
   }
   ASSERT_FALSE( tr.taken.empty() ) << "no commit seen";
   ASSERT_TRUE( checkpoints.rbegin()->second == final_state ) << "the last checkpoint is not the result: " << t::first_difference( checkpoints.rbegin()->second, final_state );

   const std::vector< t::crash_point > points = t::crash_points( tr, sc.sample, seed ^ std::hash< std::string >()( sc.name ) );
   std::map< std::string, int > by_mode;
   int failures = 0, not_reached = 0;
   for( const auto& p : points ) {
      const fs::path dir = fresh( "crashed" );
      const fs::path out = root / "crashed.out";
      const int code = t::run_process( sc.command( dir ), t::joined( t::crash_env( dir, p.at, p.mode, seed ), sc.env ), out );
      const std::string where = sc.name + ": crash after event " + std::to_string( p.at ) + " of " + std::to_string( tr.events + 1 ) + " (" + p.mode +
                                ", BENCHLOG_DURABILITY_SEED=" + std::to_string( seed ) + ")";
      if( code != t::power_cut_exit ) {
         ++not_reached;   // the run took another path (a commit a second later): no crash to check
         EXPECT_LE( not_reached, 2 ) << where << ": exit " << code << "\n" << t::slurp( out );
         continue;
      }
      ++by_mode[ p.mode ];
      const t::state after = t::read_state( dir / "target.db" );
      // The last checkpoint already finished (durable) at the crash point.
      int finished = 0;
      for( const auto& [ j, at ] : tr.durable ) {
         if( at <= p.at ) {
            finished = std::max( finished, j );
         }
      }
      const bool at_exit = p.at == tr.events + 1;
      bool ok = !after.exists || after.integrity == "ok";
      bool matches = false;
      for( auto c = checkpoints.lower_bound( at_exit ? checkpoints.rbegin()->first : finished ); c != checkpoints.end(); ++c ) {
         matches = matches || after == c->second;
      }
      // A new database: the file SQLite creates before its first commit holds nothing yet.
      matches = matches || ( finished == 0 && !at_exit && !initial.exists && empty_schema( after ) );
      ok = ok && matches;
      // Again, without a crash: the same database as the uncrashed run.
      const int again = t::run_process( sc.command( dir ), sc.env, root / "again.out" );
      const t::state redone = t::read_state( dir / "target.db" );
      const bool same = again == 0 && redone == final_state;
      if( !ok || !same ) {
         ++failures;
         if( failures <= 5 ) {
            std::ostringstream why;
            why << where << ":\n";
            if( !ok ) {
               why << "  after the reboot: " << t::describe( after ) << "; checkpoints at or after " << finished << ":";
               for( auto c = checkpoints.lower_bound( finished ); c != checkpoints.end(); ++c ) {
                  why << "\n    " << c->first << ": " << t::describe( c->second ) << " (differs: " << t::first_difference( after, c->second ) << ")";
               }
               why << "\n";
            }
            if( !same ) {
               why << "  re-run: exit " << again << ", " << t::describe( redone ) << " vs uncrashed " << t::describe( final_state ) << ": " << t::first_difference( redone, final_state ) << "\n"
                   << t::slurp( root / "again.out" );
            }
            ADD_FAILURE() << why.str();
         }
      }
   }
   std::cout << "[durability] " << sc.name << ": " << tr.events << " events + exit, " << tr.taken.size() << " commits; " << points.size() - std::size_t( not_reached )
             << " crash points (drop " << by_mode[ "drop" ] << ", keep " << by_mode[ "keep" ] << ", torn " << by_mode[ "torn" ] << "), seed " << seed << ": "
             << ( failures == 0 ? std::string( "every check held" ) : std::to_string( failures ) + " failed" ) << "\n";
   EXPECT_EQ( failures, 0 );
}

void copy_in( const fs::path& from, const fs::path& to )
{
   fs::copy_file( from, to, fs::copy_options::overwrite_existing );
   fs::permissions( to, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::add );
}

// A database holding the first corpus log, made once without the simulator.
const fs::path& base_database()
{
   static scratch dir;
   static const fs::path db = [] {
      const fs::path p = dir / "base.db";
      const int code = t::run_process( benchlog_command( { "merge", "-q", "-d", p.string(), corpus_logs()[ 0 ] } ), {}, dir / "out" );
      if( code != 0 ) {
         throw std::runtime_error( "cannot make the base database: " + t::slurp( dir / "out" ) );
      }
      return p;
   }();
   return db;
}

class sqlite_crash : public ::testing::Test {
protected:
   void SetUp() override
   {
      if( t::under_address_sanitizer ) {
         GTEST_SKIP() << "LD_PRELOAD of an uninstrumented library under AddressSanitizer";
      }
      if( !t::have_shared_corpus() ) {
         GTEST_SKIP() << "no ../shared/corpus";
      }
   }
};

std::vector< std::string > merge_args( const fs::path& dir, const std::vector< std::string >& extra, const std::vector< std::string >& inputs )
{
   return benchlog_command( t::joined( t::joined( { "merge", "-d", ( dir / "target.db" ).string() }, extra ), inputs ) );
}

void nothing( const fs::path& ) {}
void existing( const fs::path& dir ) { copy_in( base_database(), dir / "target.db" ); }

}  // namespace

TEST_F( sqlite_crash, merge_into_a_new_database )
{
   for( const char* every : { "1", "256", "100000" } ) {
      sweep( { std::string( "merge, new database, --commit-every " ) + every, nothing,
               [ every ]( const fs::path& d ) { return merge_args( d, { "--commit-every", every }, corpus_logs() ); }, {}, 10 } );
   }
}

TEST_F( sqlite_crash, merge_into_an_existing_database )
{
   const auto logs = corpus_logs();
   const std::vector< std::string > rest( logs.begin() + 1, logs.end() );
   for( const char* every : { "1", "256", "100000" } ) {
      sweep( { std::string( "merge, existing database, --commit-every " ) + every, existing,
               [ every, rest ]( const fs::path& d ) { return merge_args( d, { "--commit-every", every }, rest ); }, {}, 10 } );
   }
}

TEST_F( sqlite_crash, merge_replace )
{
   sweep( { "merge --replace", existing, []( const fs::path& d ) { return merge_args( d, { "--replace" }, corpus_logs() ); }, {}, 16 } );
}

TEST_F( sqlite_crash, merge_of_databases )
{
   const fs::path dbs = t::shared_dir() / "corpus" / "public-db";
   const std::vector< std::string > inputs{ ( dbs / "freeyyc__OMPL_QT_Integration__databaseRRTPassoCercado.db" ).string(),
                                            ( dbs / "davetcoleman__pr2_benchmarking__results__benchmark.db" ).string() };
   sweep( { "merge of databases", existing, [ inputs ]( const fs::path& d ) { return merge_args( d, {}, inputs ); }, {}, 16 } );
}

TEST_F( sqlite_crash, migrate )
{
   const fs::path old = t::shared_dir() / "corpus" / "public-db" / "MobMonRob__path_planning_master_thesis__benchmark.db";
   sweep( { "migrate", [ old ]( const fs::path& d ) { copy_in( old, d / "target.db" ); },
            []( const fs::path& d ) { return benchlog_command( { "migrate", ( d / "target.db" ).string() } ); }, {}, 16 } );
}

#ifdef BENCHLOG_PYTHON_DIR
TEST_F( sqlite_crash, python_merge )
{
   const std::vector< std::string > env{ std::string( "PYTHONPATH=" ) + BENCHLOG_PYTHON_DIR, "PYTHONDONTWRITEBYTECODE=1" };
   for( const char* every : { "1", "256" } ) {
      sweep( { std::string( "Python merge(), commit_every=" ) + every, existing,
               [ every ]( const fs::path& d ) {
                  return t::joined( { BENCHLOG_PYTHON3, "-c",
                                 std::string( "import sys, benchlog; s = benchlog.merge(sys.argv[1], sys.argv[2:], commit_every=" ) + every + "); print(s.merged, 'merged')",
                                 ( d / "target.db" ).string() },
                               corpus_logs() );
               },
               env, 8 } );
   }
}
#endif
