// What the power-cut sweeps share: running a process under the simulator
// (crash_preload.cpp), its trace, and which crash points a run sweeps.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace benchlog::test {

namespace fs = std::filesystem;

inline constexpr int power_cut_exit = 77;   // crash_preload.cpp's _exit
inline constexpr int timed_out = -2;
inline constexpr int died = -3;

inline const char* const crash_modes[] = { "drop", "keep", "torn" };

// Runs argv with `env` added (and any inherited LD_PRELOAD/BENCHLOG_CRASH_* dropped),
// stdout and stderr into `output`; the exit code, or timed_out/died. Its $TMPDIR is the
// folder "tmp" beside `output`, emptied first: what a killed merge leaves there (its
// temporary copy) goes with the test's folder.
inline int run_process( const std::vector< std::string >& argv, const std::vector< std::string >& env, const fs::path& output )
{
   const fs::path tmp = output.parent_path() / "tmp";
   std::error_code ec;
   fs::remove_all( tmp, ec );
   fs::create_directories( tmp );
   process_options o;
   o.env = env;
   o.env.push_back( "TMPDIR=" + tmp.string() );
   o.drop_env = { "LD_PRELOAD=", "BENCHLOG_CRASH_" };
   o.timeout_seconds = 120;
   o.merge_stderr = true;
   const process_result r = run( argv, o );
   std::ofstream( output, std::ios::binary ) << r.out;
   return r.timed_out ? timed_out : r.status < 0 || r.signal != 0 ? died : r.status;
}

inline std::vector< std::string > joined( std::vector< std::string > a, const std::vector< std::string >& b )
{
   a.insert( a.end(), b.begin(), b.end() );
   return a;
}

inline std::string slurp( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   return std::string( std::istreambuf_iterator< char >( in ), std::istreambuf_iterator< char >() );
}

// The simulator's environment: watch `dir`, crash after event `at` (0: never).
inline std::vector< std::string > crash_env( const fs::path& dir, std::uint64_t at, const std::string& mode, std::uint64_t seed, const fs::path& trace = {},
                                             const fs::path& target = {} )
{
   std::vector< std::string > env{ std::string( "LD_PRELOAD=" ) + BENCHLOG_CRASH_PRELOAD, "BENCHLOG_CRASH_DIR=" + fs::absolute( dir ).string(),
                                   "BENCHLOG_CRASH_AT=" + std::to_string( at ), "BENCHLOG_CRASH_MODE=" + mode, "BENCHLOG_CRASH_SEED=" + std::to_string( seed ) };
   if( !trace.empty() ) {
      env.push_back( "BENCHLOG_CRASH_TRACE=" + trace.string() );
   }
   if( !target.empty() ) {
      env.push_back( "BENCHLOG_CRASH_TARGET=" + fs::absolute( target ).string() );
   }
   return env;
}

// A run without a crash: its events and the target's checkpoints (snapshot j: the
// event it was taken at, and the event from which it is durable).
struct trace {
   std::uint64_t events = 0;
   std::map< int, std::uint64_t > taken;
   std::map< int, std::uint64_t > durable;
};

inline trace read_trace( const fs::path& p )
{
   trace t;
   std::ifstream in( p );
   std::string word;
   while( in >> word ) {
      if( word == "events" ) {
         in >> t.events;
      }
      else {
         int j = 0;
         std::uint64_t at = 0;
         in >> j >> at;
         ( word == "snap" ? t.taken : t.durable )[ j ] = at;
      }
   }
   return t;
}

// The sweep's seed: the date (YYYYMMDD, UTC) unless BENCHLOG_DURABILITY_SEED says.
inline std::uint64_t sweep_seed()
{
   if( const char* s = std::getenv( "BENCHLOG_DURABILITY_SEED" ) ) {
      return std::strtoull( s, nullptr, 10 );
   }
   const std::time_t now = std::time( nullptr );
   std::tm utc{};
   gmtime_r( &now, &utc );
   return std::uint64_t( ( utc.tm_year + 1900 ) * 10000 + ( utc.tm_mon + 1 ) * 100 + utc.tm_mday );
}

inline bool full_sweep()
{
   const char* s = std::getenv( "BENCHLOG_DURABILITY_FULL" );
   return s != nullptr && *s == '1';
}

struct crash_point {
   std::uint64_t at;
   std::string mode;
};

// The points a run sweeps out of 1..events+1 (the last: at exit): in the full sweep
// every one in every mode; otherwise `sample` points drawn by the seed (half as many
// under the sanitizers) in one mode each, plus the points where a checkpoint became
// durable and the exit, in every mode (where the promises change hands).
inline std::vector< crash_point > crash_points( const trace& t, std::size_t sample, std::uint64_t seed )
{
   std::vector< crash_point > out;
   const std::uint64_t last = t.events + 1;
   if( full_sweep() ) {
      for( std::uint64_t at = 1; at <= last; ++at ) {
         for( const char* m : crash_modes ) {
            out.push_back( { at, m } );
         }
      }
      return out;
   }
   if( under_address_sanitizer ) {
      sample = std::max< std::size_t >( 1, sample / 2 );
   }
   std::mt19937_64 rng( seed );
   std::set< std::uint64_t > every_mode{ last };
   for( const auto& [ j, at ] : t.durable ) {
      every_mode.insert( at );
      every_mode.insert( at + 1 );
   }
   for( const std::uint64_t at : every_mode ) {
      if( at <= last ) {
         for( const char* m : crash_modes ) {
            out.push_back( { at, m } );
         }
      }
   }
   for( std::size_t i = 0; i < sample && t.events > 0; ++i ) {
      out.push_back( { 1 + rng() % t.events, crash_modes[ rng() % 3 ] } );
   }
   return out;
}

// Why the simulator cannot run here ("" when it can): under AddressSanitizer an
// uninstrumented library is refused in LD_PRELOAD; the sweeps need the corpus.
inline std::string why_not_simulated()
{
   if( under_address_sanitizer ) {
      return "LD_PRELOAD of an uninstrumented library under AddressSanitizer";
   }
   return have_shared_corpus() ? std::string() : std::string( "no ../shared/corpus" );
}

}  // namespace benchlog::test

#define BENCHLOG_NEED_SIMULATOR()                                                 \
   do {                                                                           \
      if( const std::string why = ::benchlog::test::why_not_simulated(); !why.empty() ) { \
         GTEST_SKIP() << why;                                                     \
      }                                                                           \
   } while( false )
