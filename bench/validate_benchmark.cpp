// Speed of validation (issue 2: "a 20 MB log at 300 MB/s or more"): a 20 MB log
// made from a real OMPL 1.5.2 log by repeating each planner's run rows (and
// progress rows), validated from a file (memory-mapped, as `benchlog validate`
// does), from memory, and parsed without the validator (the grammar's share).
//
//   validate_benchmark [--benchmark_filter=...]
//   validate_benchmark --write-log=PATH   writes the 20 MB log and exits
//                                          (bench/validate_vs_reference.sh uses it)
// Environment: BENCHLOG_VALIDATE_SOURCE=log (another source), BENCHLOG_VALIDATE_MB=n.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "benchlog/document.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/writer.hpp"

namespace {

namespace fs = std::filesystem;

fs::path source_log()
{
   if( const char* s = std::getenv( "BENCHLOG_VALIDATE_SOURCE" ) ) {
      return s;
   }
   const fs::path shared = fs::path( BENCHLOG_SHARED_DIR ) / "corpus" / "dialects" / "ompl-1.5.2.log";
   return fs::exists( shared ) ? shared : fs::path( BENCHLOG_SOURCE_DIR ) / "fixtures" / "valid" / "ompl-1.6-two-planners.log";
}

double target_megabytes()
{
   const char* mb = std::getenv( "BENCHLOG_VALIDATE_MB" );
   return mb != nullptr ? std::atof( mb ) : 20.0;
}

// The source with every planner's rows repeated `times` times.
std::string repeated( const benchlog::document& source, std::size_t times )
{
   benchlog::document doc = source;
   for( auto& p : doc.planners ) {
      const auto rows = p.runs;
      p.runs.clear();
      for( std::size_t k = 0; k < times; ++k ) {
         p.runs.insert( p.runs.end(), rows.begin(), rows.end() );
      }
      p.header.run_count.count = std::to_string( p.runs.size() );
      if( p.progress ) {
         const auto progress = p.progress->runs;
         p.progress->runs.clear();
         for( std::size_t k = 0; k < times; ++k ) {
            p.progress->runs.insert( p.progress->runs.end(), progress.begin(), progress.end() );
         }
         p.progress->header.run_count.count = std::to_string( p.progress->runs.size() );
      }
   }
   return benchlog::to_log_string( doc );
}

const std::string& big_log()
{
   static const std::string text = [] {
      const benchlog::read_result source = benchlog::read_file( source_log().string() );
      if( !source.parsed ) {
         std::fprintf( stderr, "cannot read %s\n", source_log().c_str() );
         std::exit( 1 );
      }
      // The preamble (setup text, cpuinfo) is written once; the rows `times` times.
      const double once = double( repeated( source.doc, 1 ).size() );
      const double rows = double( repeated( source.doc, 2 ).size() ) - once;
      const auto times = std::size_t( ( target_megabytes() * 1e6 - once ) / rows ) + 2;
      return repeated( source.doc, times );
   }();
   return text;
}

bool wrote_file = false;

const fs::path& big_log_file()
{
   static const fs::path path = [] {
      wrote_file = true;
      const char* tmp = std::getenv( "TMPDIR" );
      const fs::path p = fs::path( tmp != nullptr && *tmp != '\0' ? tmp : "/tmp" ) / ( "benchlog-validate-bench-" + std::to_string( ::getpid() ) + ".log" );
      std::ofstream out( p, std::ios::binary );
      out << big_log();
      return p;
   }();
   return path;
}

void expect_valid( benchmark::State& state, const benchlog::validation_report& r )
{
   if( !r.valid() || r.runs == 0 ) {
      state.SkipWithError( "the generated log is not valid" );
   }
}

void validate_file( benchmark::State& state )
{
   const fs::path& path = big_log_file();
   std::size_t runs = 0;
   for( auto _ : state ) {
      const auto report = benchlog::validate_file( path.string() );
      expect_valid( state, report );
      runs = report.runs;
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( big_log().size() ) );
   state.counters[ "MB" ] = double( big_log().size() ) / 1e6;
   state.counters[ "runs" ] = double( runs );
}

void validate_string( benchmark::State& state )
{
   const std::string& text = big_log();
   for( auto _ : state ) {
      const auto report = benchlog::validate_string( text, "big.log" );
      expect_valid( state, report );
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( text.size() ) );
}

// The grammar and the row splitting alone: what the validator adds is the difference.
void parse_only( benchmark::State& state )
{
   const std::string& text = big_log();
   struct counting : benchlog::handler {
      std::size_t cells = 0;
      void on_run( const benchlog::run_view& row ) override { cells += row.cells->size(); }
   };
   for( auto _ : state ) {
      counting h;
      const auto r = benchlog::parse_string( text, "big.log", h );
      if( !r.ok ) {
         state.SkipWithError( "parse failed" );
      }
      benchmark::DoNotOptimize( h.cells );
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( text.size() ) );
}

BENCHMARK( validate_file )->Unit( benchmark::kMillisecond )->MinTime( 2.0 );
BENCHMARK( validate_string )->Unit( benchmark::kMillisecond )->MinTime( 2.0 );
BENCHMARK( parse_only )->Unit( benchmark::kMillisecond )->MinTime( 2.0 );

}  // namespace

int main( int argc, char** argv )
{
   for( int k = 1; k < argc; ++k ) {
      if( std::strncmp( argv[ k ], "--write-log=", 12 ) == 0 ) {
         std::ofstream out( argv[ k ] + 12, std::ios::binary );
         out << big_log();
         return out ? 0 : 3;
      }
   }
   benchmark::Initialize( &argc, argv );
   if( benchmark::ReportUnrecognizedArguments( argc, argv ) ) {
      return 2;
   }
   std::fprintf( stderr, "source: %s; generated log: %.1f MB\n", source_log().c_str(), double( big_log().size() ) / 1e6 );
   benchmark::RunSpecifiedBenchmarks();
   benchmark::Shutdown();
   if( wrote_file ) {
      std::error_code ec;
      fs::remove( big_log_file(), ec );
   }
   return 0;
}
