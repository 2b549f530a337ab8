// The power-cut sweep of a command that writes a SQLite database (the checks are
// listed in sqlite_crash_test.cpp), shared with postgres_crash_test.cpp (export --to
// sqlite).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "crash_sweep.hpp"
#include "fault_sweep.hpp"
#include "test_paths.hpp"

namespace benchlog::test {

using durability_scratch = memory_dir;

struct scenario {
   std::string name;
   std::function< void( const fs::path& dir ) > setup;                        // the start, in the watched folder
   std::function< std::vector< std::string >( const fs::path& dir ) > command;   // target: dir/target.db
   std::vector< std::string > env;
   std::size_t sample = 12;
};

inline std::vector< std::string > benchlog_command( std::vector< std::string > args )
{
   args.insert( args.begin(), benchlog_exe().string() );
   return args;
}

inline bool empty_schema( const state& s )
{
   return s.exists && s.rows.empty();
}

inline void sweep( const scenario& sc )
{
   const std::uint64_t seed = sweep_seed();
   durability_scratch root;
   auto fresh = [ & ]( const std::string& name ) {
      const fs::path d = root / name;
      fs::remove_all( d );
      fs::create_directory( d );
      sc.setup( d );
      return d;
   };
   const state initial = read_state( fresh( "initial" ) / "target.db" );

   // The run without a crash.
   const fs::path traced = fresh( "traced" );
   const fs::path trace_file = root / "trace";
   const int traced_code = run_process( sc.command( traced ), joined( crash_env( traced, 0, "drop", seed, trace_file, traced / "target.db" ), sc.env ), root / "traced.out" );
   ASSERT_EQ( traced_code, 0 ) << slurp( root / "traced.out" );
   const trace tr = read_trace( trace_file );
   const state final_state = read_state( traced / "target.db" );
   ASSERT_EQ( final_state.integrity, "ok" );
   std::map< int, state > checkpoints{ { 0, initial } };
   for( const auto& [ j, at ] : tr.taken ) {
      checkpoints[ j ] = read_state( trace_file.string() + "." + std::to_string( j ) );
   }
   ASSERT_FALSE( tr.taken.empty() ) << "no commit seen";
   ASSERT_TRUE( checkpoints.rbegin()->second == final_state ) << "the last checkpoint is not the result: " << first_difference( checkpoints.rbegin()->second, final_state );

   const std::vector< crash_point > points = crash_points( tr, sc.sample, seed ^ std::hash< std::string >()( sc.name ) );
   std::map< std::string, int > by_mode;
   int failures = 0, not_reached = 0;
   for( const auto& p : points ) {
      const fs::path dir = fresh( "crashed" );
      const fs::path out = root / "crashed.out";
      const int code = run_process( sc.command( dir ), joined( crash_env( dir, p.at, p.mode, seed ), sc.env ), out );
      const std::string where = sc.name + ": crash after event " + std::to_string( p.at ) + " of " + std::to_string( tr.events + 1 ) + " (" + p.mode +
                                ", BENCHLOG_DURABILITY_SEED=" + std::to_string( seed ) + ")";
      if( code != power_cut_exit ) {
         ++not_reached;   // the run took another path (a commit a second later): no crash to check
         EXPECT_LE( not_reached, 2 ) << where << ": exit " << code << "\n" << slurp( out );
         continue;
      }
      ++by_mode[ p.mode ];
      const state after = read_state( dir / "target.db" );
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
      const int again = run_process( sc.command( dir ), sc.env, root / "again.out" );
      const state redone = read_state( dir / "target.db" );
      const bool same = again == 0 && redone == final_state;
      if( !ok || !same ) {
         ++failures;
         if( failures <= 5 ) {
            std::ostringstream why;
            why << where << ":\n";
            if( !ok ) {
               why << "  after the reboot: " << describe( after ) << "; checkpoints at or after " << finished << ":";
               for( auto c = checkpoints.lower_bound( finished ); c != checkpoints.end(); ++c ) {
                  why << "\n    " << c->first << ": " << describe( c->second ) << " (differs: " << first_difference( after, c->second ) << ")";
               }
               why << "\n";
            }
            if( !same ) {
               why << "  re-run: exit " << again << ", " << describe( redone ) << " vs uncrashed " << describe( final_state ) << ": " << first_difference( redone, final_state ) << "\n"
                   << slurp( root / "again.out" );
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

}  // namespace benchlog::test
