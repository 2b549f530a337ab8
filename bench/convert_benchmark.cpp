// Speed of `benchlog convert` (log -> JSON, JSON Lines, CSV) on a generated
// 20 MB log in OMPL's layout: parse, validate and convert in one pass, output to
// a stream that discards it (issue 4 asks for 150 MB/s or more).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <streambuf>
#include <string>
#include <unistd.h>

#include "benchlog/csv.hpp"
#include "benchlog/json.hpp"
#include "benchlog/validator.hpp"

namespace {

// Roughly what OMPL 1.6 writes for 8 geometric planners with progress properties.
std::string generate_log( std::size_t target_bytes )
{
   std::mt19937_64 random( 42 );
   std::uniform_real_distribution< double > real( 0.0, 10.0 );
   std::uniform_int_distribution< int > integer( 0, 100000 );
   auto g = [ & ]( double v ) {
      char b[ 32 ];
      std::snprintf( b, sizeof( b ), "%g", v );
      return std::string( b );
   };
   const char* const properties[] = { "approximate solution BOOLEAN", "correct solution BOOLEAN", "correct solution strict BOOLEAN", "graph motions INTEGER", "graph states INTEGER", "memory REAL", "simplification time REAL", "simplified correct solution BOOLEAN", "simplified correct solution strict BOOLEAN", "simplified solution clearance REAL", "simplified solution length REAL", "simplified solution segments INTEGER", "simplified solution smoothness REAL", "solution clearance REAL", "solution difference REAL", "solution length REAL", "solution segments INTEGER", "solution smoothness REAL", "solved BOOLEAN", "status ENUM", "time REAL", "valid segment fraction REAL", "best cost REAL", "iterations INTEGER" };
   std::string head = "OMPL version 1.6.0\nExperiment generated\n1 experiment properties\nwall height REAL = 0.9\nRunning on bench\nStarting at 2026-12-13 00:00:00\n<<<|\nsetup\n|>>>\n<<<|\ncpu\n|>>>\n42 is the random seed\n10 seconds per run\n4096 MB per run\n";
   const std::size_t planners = 8;
   // Bytes per run: a row of 24 values plus a progress row of 10 samples.
   const std::size_t runs = target_bytes / planners / 330;
   head += std::to_string( runs ) + " runs per planner\n123.4 seconds spent to collect the data\n1 enum type\nstatus|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|Exact solution|Crash|Abort|Infeasible\n";
   head += std::to_string( planners ) + " planners\n";
   std::string log = head;
   for( std::size_t p = 0; p < planners; ++p ) {
      log += "geometric_Planner" + std::to_string( p ) + "\n2 common properties\ngoal_bias = 0.05\nrange = 0\n";
      log += std::to_string( std::size( properties ) ) + " properties for each run\n";
      for( const char* prop : properties ) {
         log += std::string( prop ) + '\n';
      }
      log += std::to_string( runs ) + " runs\n";
      for( std::size_t r = 0; r < runs; ++r ) {
         for( const char* prop : properties ) {
            const std::string type = std::string( prop ).substr( std::string( prop ).rfind( ' ' ) + 1 );
            if( type == "BOOLEAN" ) {
               log += integer( random ) % 2 == 0 ? "0" : "1";
            }
            else if( type == "INTEGER" ) {
               log += std::to_string( integer( random ) );
            }
            else if( type == "ENUM" ) {
               log += "6";
            }
            else {
               log += g( real( random ) );
            }
            log += "; ";
         }
         log += '\n';
      }
      log += "3 progress properties for each run\nbest cost REAL\niterations INTEGER\ntime REAL\n" + std::to_string( runs ) + " runs\n";
      for( std::size_t r = 0; r < runs; ++r ) {
         for( int s = 1; s <= 10; ++s ) {
            log += g( real( random ) ) + ',' + std::to_string( integer( random ) ) + ',' + g( 0.05 * s ) + ",;";
         }
         log += '\n';
      }
      log += ".\n";
   }
   return log;
}

class discard : public std::streambuf {
protected:
   int_type overflow( int_type c ) override { return c; }
   std::streamsize xsputn( const char* /*s*/, std::streamsize n ) override { return n; }
};

const std::string& log_path()
{
   static const std::string path = [] {
      const std::string p = ( std::filesystem::temp_directory_path() / ( "benchlog-convert-bench-" + std::to_string( ::getpid() ) + ".log" ) ).string();
      std::ofstream( p, std::ios::binary ) << generate_log( 20u << 20 );
      return p;
   }();
   return path;
}

template< typename Make >
void convert( benchmark::State& state, Make&& make )
{
   const std::string& path = log_path();
   const auto size = std::filesystem::file_size( path );
   discard sink;
   std::ostream out( &sink );
   for( auto _ : state ) {
      benchlog::validator check( path );
      auto converter = make( out );
      benchlog::tee_handler both( { &check, converter.get() } );
      const auto parsed = benchlog::parse_file( path, both );
      if( !check.finish( parsed ).valid() ) {
         state.SkipWithError( "the generated log is invalid" );
         break;
      }
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( size ) );
   state.counters[ "log_MB" ] = double( size ) / 1e6;
}

void log_to_json( benchmark::State& state )
{
   convert( state, []( std::ostream& out ) { return std::make_unique< benchlog::json::document_writer >( out ); } );
}

void log_to_jsonl( benchmark::State& state )
{
   convert( state, []( std::ostream& out ) { return std::make_unique< benchlog::json::lines_writer >( out ); } );
}

void log_to_csv( benchmark::State& state )
{
   convert( state, []( std::ostream& out ) { return std::make_unique< benchlog::csv::writer >( out, benchlog::csv::table::runs ); } );
}

void log_to_csv_progress( benchmark::State& state )
{
   convert( state, []( std::ostream& out ) { return std::make_unique< benchlog::csv::writer >( out, benchlog::csv::table::progress ); } );
}

// The baseline: parse and validate only.
void validate_only( benchmark::State& state )
{
   convert( state, []( std::ostream& /*out*/ ) { return std::make_unique< benchlog::handler >(); } );
}

}  // namespace

BENCHMARK( validate_only )->Unit( benchmark::kMillisecond )->UseRealTime();
BENCHMARK( log_to_json )->Unit( benchmark::kMillisecond )->UseRealTime();
BENCHMARK( log_to_jsonl )->Unit( benchmark::kMillisecond )->UseRealTime();
BENCHMARK( log_to_csv )->Unit( benchmark::kMillisecond )->UseRealTime();
BENCHMARK( log_to_csv_progress )->Unit( benchmark::kMillisecond )->UseRealTime();

int main( int argc, char** argv )
{
   benchmark::Initialize( &argc, argv );
   benchmark::RunSpecifiedBenchmarks();
   benchmark::Shutdown();
   std::remove( log_path().c_str() );
   return 0;
}
