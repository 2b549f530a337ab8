// Shared by the compare tests: random samples, running benchlog, writing small
// benchmark databases.
#pragma once

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace benchlog::test {

// benchlog ARGUMENTS (split by the shell), without colours.
inline process_result benchlog_command( const std::string& arguments )
{
   process_options o;
   o.env = { "NO_COLOR=" };
   return run_shell( shell_quote( benchlog_exe().string() ) + " " + arguments, o );
}

inline std::string slurp( const std::filesystem::path& p )
{
   std::ifstream in( p );
   return std::string( std::istreambuf_iterator< char >( in ), {} );
}

// The width of the widest line of a text.
inline std::size_t widest_line( const std::string& text )
{
   std::size_t widest = 0;
   std::size_t start = 0;
   while( start < text.size() ) {
      std::size_t end = text.find( '\n', start );
      if( end == std::string::npos ) {
         end = text.size();
      }
      widest = std::max( widest, end - start );
      start = end + 1;
   }
   return widest;
}

inline std::string numbers( const std::vector< double >& v )
{
   std::ostringstream s;
   s.precision( 17 );
   for( std::size_t i = 0; i < v.size(); ++i ) {
      s << ( i ? "," : "" ) << v[ i ];
   }
   return s.str();
}

// "id v1 v2 ..." lines of a reference script's output; NA -> NaN.
inline std::map< int, std::vector< double > > read_results( const std::filesystem::path& file )
{
   std::map< int, std::vector< double > > out;
   std::ifstream in( file );
   std::string line;
   while( std::getline( in, line ) ) {
      std::istringstream s( line );
      int id = 0;
      s >> id;
      std::string word;
      auto& v = out[ id ];
      while( s >> word ) {
         v.push_back( word == "NA" || word == "nan" ? std::nan( "" ) : std::strtod( word.c_str(), nullptr ) );
      }
   }
   return out;
}

// One run of a synthetic benchmark database.
struct synthetic_run {
   double time = 0;
   bool solved = true;
   double length = 0;
};
struct synthetic_experiment {
   std::string name;
   std::string version;
   std::string planner = "geometric_RRTConnect";
   double time_limit = 10;
   std::vector< synthetic_run > runs;
   int obstacles = 0;   // the num_obstacles parameter: experiments that differ in it are kept apart
};

// Writes the tables ompl_benchmark_statistics writes (the columns compare reads).
inline void write_database( const std::filesystem::path& path, const std::vector< synthetic_experiment >& experiments )
{
   sqlite3* db = nullptr;
   sqlite3_open( path.c_str(), &db );
   sqlite3_exec( db,
                 "CREATE TABLE experiments(id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), "
                 "hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT, num_obstacles INTEGER);"
                 "CREATE TABLE plannerConfigs(id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);"
                 "CREATE TABLE runs(id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER, time REAL, solved BOOLEAN, solution_length REAL);"
                 "BEGIN;",
                 nullptr, nullptr, nullptr );
   std::map< std::string, sqlite3_int64 > planners;
   sqlite3_stmt* experiment = nullptr;
   sqlite3_stmt* planner = nullptr;
   sqlite3_stmt* run = nullptr;
   sqlite3_prepare_v2( db, "INSERT INTO experiments(name, timelimit, memorylimit, runcount, version, num_obstacles) VALUES(?, ?, 4096, ?, ?, ?)", -1, &experiment, nullptr );
   sqlite3_prepare_v2( db, "INSERT INTO plannerConfigs(name, settings) VALUES(?, '')", -1, &planner, nullptr );
   sqlite3_prepare_v2( db, "INSERT INTO runs(experimentid, plannerid, time, solved, solution_length) VALUES(?, ?, ?, ?, ?)", -1, &run, nullptr );
   for( std::size_t i = 0; i < experiments.size(); ++i ) {
      const auto& e = experiments[ i ];
      if( planners.count( e.planner ) == 0 ) {
         sqlite3_bind_text( planner, 1, e.planner.c_str(), -1, SQLITE_TRANSIENT );
         sqlite3_step( planner );
         sqlite3_reset( planner );
         planners[ e.planner ] = sqlite3_last_insert_rowid( db );
      }
      sqlite3_bind_text( experiment, 1, e.name.c_str(), -1, SQLITE_TRANSIENT );
      sqlite3_bind_double( experiment, 2, e.time_limit );
      sqlite3_bind_int64( experiment, 3, static_cast< sqlite3_int64 >( e.runs.size() ) );
      sqlite3_bind_text( experiment, 4, e.version.c_str(), -1, SQLITE_TRANSIENT );
      sqlite3_bind_int64( experiment, 5, static_cast< sqlite3_int64 >( e.obstacles ) );
      sqlite3_step( experiment );
      sqlite3_reset( experiment );
      const sqlite3_int64 id = sqlite3_last_insert_rowid( db );
      for( const auto& r : e.runs ) {
         sqlite3_bind_int64( run, 1, id );
         sqlite3_bind_int64( run, 2, planners[ e.planner ] );
         sqlite3_bind_double( run, 3, r.time );
         sqlite3_bind_int( run, 4, r.solved ? 1 : 0 );
         if( r.solved ) {
            sqlite3_bind_double( run, 5, r.length );
         }
         else {
            sqlite3_bind_null( run, 5 );
         }
         sqlite3_step( run );
         sqlite3_reset( run );
      }
   }
   sqlite3_finalize( experiment );
   sqlite3_finalize( planner );
   sqlite3_finalize( run );
   sqlite3_exec( db, "COMMIT;", nullptr, nullptr, nullptr );
   sqlite3_close( db );
}

// Lognormal solve times (log-sd `sdlog`) times `factor`, censored at `limit`; a
// run that exceeds the limit is unsolved, with time = the limit, as OMPL records it.
inline std::vector< synthetic_run > lognormal_runs( std::mt19937_64& rng, std::size_t n, double sdlog, double factor, double limit )
{
   std::lognormal_distribution< double > time( 0.0, sdlog );
   std::normal_distribution< double > length( 10.0, 1.0 );
   std::vector< synthetic_run > out;
   for( std::size_t i = 0; i < n; ++i ) {
      const double t = time( rng ) * factor;
      out.push_back( t <= limit ? synthetic_run{ t, true, length( rng ) } : synthetic_run{ limit, false, 0 } );
   }
   return out;
}

}  // namespace benchlog::test
