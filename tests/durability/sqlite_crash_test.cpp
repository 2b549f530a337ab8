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

#include "sqlite_sweep.hpp"

namespace {

namespace fs = std::filesystem;
namespace t = benchlog::test;

using scratch = t::durability_scratch;
using t::benchlog_command;
using t::scenario;
using t::sweep;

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
      BENCHLOG_NEED_SIMULATOR();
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
   sweep( { "merge of databases", existing, [ inputs ]( const fs::path& d ) { return merge_args( d, {}, inputs ); }, {}, 8 } );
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
