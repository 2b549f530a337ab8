// emit_log LOG [RUNS]: benchmarks toyplan's planners on a 2-D grid and writes
// what OMPL's Benchmark would write, with benchlog's writer API. The log then
// validates (`benchlog conform LOG`), merges with OMPL's logs (`benchlog merge`)
// and is read by ompl_benchmark_statistics.
#include <benchlog/log_writer.hpp>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "toy_planners.hpp"

namespace {

struct configuration {
   const char* name;
   double weight = 1.0;                      // A*
   toyplan::random_walk_settings walk{};     // random walk
   bool is_walk = false;
};

// The run properties OMPL writes too use OMPL's names, so that Planner Arena
// shows both libraries' planners side by side.
void record( benchlog::run_recorder& run, const toyplan::result& r )
{
   run.set( { { "time", r.time }, { "solved", r.solved }, { "iterations", r.iterations } } );
   run.set_status( r.solved ? benchlog::planner_status::exact_solution : benchlog::planner_status::timeout );
   if( r.solved ) {   // no path, no length: the cell stays empty
      run.set( "solution length", r.length() );
      run.set( "solution segments", r.path.size() - 1 );
   }
}

std::string cpu_model()
{
   std::ifstream in( "/proc/cpuinfo" );
   for( std::string line; std::getline( in, line ); ) {
      if( line.rfind( "model name", 0 ) == 0 ) {
         return line + '\n';
      }
   }
   return {};
}

}  // namespace

int main( int argc, char** argv )
{
   if( argc < 2 || argc > 3 ) {
      std::cerr << "usage: emit_log LOG [RUNS]\n";
      return 2;
   }
   const unsigned runs = argc == 3 ? unsigned( std::strtoul( argv[ 2 ], nullptr, 10 ) ) : 10u;
   const double time_limit = 0.05;
   const std::uint64_t seed = 42;

   toyplan::problem problem{ toyplan::grid_map::two_walls( 24, 24 ), { 2.5, 2.5 }, { 21.5, 21.5 } };
   const configuration configurations[] = {
      // A parameter sweep: each configuration of a planner gets a name of its own, since
      // two planners of one name in an experiment are refused (E218: readers would pool them).
      { "toy_AStar_w1", 1.0 },
      { "toy_AStar_w2", 2.0 },
      { "toy_RandomWalk_long", 1.0, { 0.05, 400000, 2000 }, true },
      { "toy_RandomWalk_short", 1.0, { 0.1, 20000, 500 }, true },
   };

   try {
      const auto started = std::chrono::steady_clock::now();
      benchlog::log_writer log( "two_walls" );
      log.set_library( "toyplan", TOYPLAN_VERSION )
         .set_seed( seed )
         .set_time_limit( time_limit )
         .set_memory_limit( 1024 )
         .set_run_count( runs )
         .set_property( "map width", problem.map.width() )
         .set_property( "map height", problem.map.height() )
         .set_property( "blocked fraction", problem.map.blocked_fraction() )
         .set_property( "map", "two walls with narrow gaps" )
         .set_setup( "toyplan grid problem (S start, G goal, # blocked):\n" + problem.map.picture( problem.start, problem.goal ) )
         .set_cpuinfo( cpu_model() );

      for( const auto& c : configurations ) {
         if( !c.is_walk ) {
            auto planner = log.add_planner( c.name, { { "weight", c.weight } } );
            for( unsigned k = 0; k < runs; ++k ) {
               auto run = planner.add_run();
               record( run, toyplan::a_star( problem, c.weight, time_limit ) );
            }
            continue;
         }
         auto planner = log.add_planner( c.name, { { "goal_bias", c.walk.goal_bias }, { "max_steps", c.walk.max_steps }, { "shortcut_attempts", c.walk.shortcut_attempts } } );
         // An anytime planner: its progress section exists even if a run never improves.
         planner.declare_progress_property( "best cost", benchlog::property_type::real );
         for( unsigned k = 0; k < runs; ++k ) {
            auto run = planner.add_run();
            double last_time = -1.0;
            double best = 0.0;
            const auto progress = [ & ]( double time, double best_cost, std::uint64_t iterations ) {
               if( time > last_time ) {   // samples need increasing times
                  run.add_progress( time, { { "best cost", best_cost }, { "iterations", iterations } } );
                  last_time = time;
               }
               best = best_cost;
            };
            const toyplan::result r = toyplan::random_walk( problem, c.walk, seed + k, time_limit, progress );
            record( run, r );
            if( r.solved ) {
               run.set( "best cost", best );   // OMPL copies the last progress values into the run
            }
         }
      }
      log.set_total_time( std::chrono::duration< double >( std::chrono::steady_clock::now() - started ).count() );
      log.write_file( argv[ 1 ] );
   }
   catch( const std::exception& e ) {
      std::cerr << "emit_log: " << e.what() << '\n';
      return 1;
   }
   return 0;
}
