// Speed and memory of `benchlog merge` (issue 3), side by side in one run:
//   - a generated 20 MB log (about 100,000 runs, the shape of a real OMPL 1.5.2
//     log: its planners' rows repeated) merged by benchlog, by Debian's
//     ompl_benchmark_statistics, and by a bare prepared-statement insert of the
//     same rows (the floor: SQLite's own cost);
//   - the peak resident set of benchlog on that log and on one 4 times larger;
//   - eight logs merged with one parser thread and with two.
// The summary at the end prints the ratios the issue asks for.
//
//   merge_benchmark [--benchmark_filter=...]
// Environment: BENCHLOG_MERGE_SOURCE=log (another shape), BENCHLOG_MERGE_KEEP=1
// (keep the generated logs), BENCHLOG_MERGE_SKIP_RSS=1 (no peak-memory runs).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "benchlog/document.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "benchlog/writer.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const char* const reference_script = "/usr/bin/ompl_benchmark_statistics";

fs::path work_dir()
{
   static const fs::path dir = [] {
      const char* tmp = std::getenv( "TMPDIR" );
      fs::path d = fs::path( tmp != nullptr && *tmp != '\0' ? tmp : "/tmp" ) / ( "benchlog-merge-bench-" + std::to_string( ::getpid() ) );
      fs::create_directories( d );
      return d;
   }();
   return dir;
}

fs::path source_log()
{
   if( const char* s = std::getenv( "BENCHLOG_MERGE_SOURCE" ) ) {
      return s;
   }
   const fs::path shared = fs::path( BENCHLOG_SHARED_DIR ) / "corpus" / "dialects" / "ompl-1.5.2.log";
   if( fs::exists( shared ) ) {
      return shared;
   }
   return fs::path( BENCHLOG_SOURCE_DIR ) / "fixtures" / "valid" / "ompl-1.6-two-planners.log";
}

// The source log with every planner's run rows (and progress rows) repeated
// until the planner has `runs` of them.
void generate( const fs::path& out, std::size_t runs_per_planner )
{
   benchlog::read_result source = benchlog::read_file( source_log().string() );
   if( !source.parsed ) {
      std::fprintf( stderr, "cannot read %s\n", source_log().c_str() );
      std::exit( 1 );
   }
   benchlog::document& doc = source.doc;
   for( auto& p : doc.planners ) {
      if( p.runs.empty() ) {
         continue;
      }
      const auto rows = p.runs;
      p.runs.clear();
      for( std::size_t i = 0; i < runs_per_planner; ++i ) {
         p.runs.push_back( rows[ i % rows.size() ] );
      }
      p.header.run_count.count = std::to_string( runs_per_planner );
      if( p.progress && !p.progress->runs.empty() ) {
         const auto progress = p.progress->runs;
         p.progress->runs.clear();
         for( std::size_t i = 0; i < runs_per_planner; ++i ) {
            p.progress->runs.push_back( progress[ i % progress.size() ] );
         }
         p.progress->header.run_count.count = std::to_string( runs_per_planner );
      }
   }
   if( doc.pre.run_count ) {
      doc.pre.run_count->value = std::to_string( runs_per_planner );
   }
   std::ofstream file( out, std::ios::binary );
   benchlog::write_log( doc, file );
}

// A log of about `megabytes` MB; returns its number of runs.
std::size_t generate_megabytes( const fs::path& out, double megabytes )
{
   generate( out, 1000 );
   const double per_thousand = double( fs::file_size( out ) );
   const auto runs = std::size_t( 1000.0 * megabytes * 1e6 / per_thousand );
   generate( out, runs );
   const benchlog::read_result check = benchlog::read_file( out.string() );
   std::size_t total = 0;
   for( const auto& p : check.doc.planners ) {
      total += p.runs.size();
   }
   return total;
}

const fs::path& log_20mb()
{
   static const fs::path path = [] {
      fs::path p = work_dir() / "ompl-20MB.log";
      const std::size_t runs = generate_megabytes( p, 20.0 );
      std::fprintf( stderr, "generated %s: %.1f MB, %zu runs\n", p.c_str(), double( fs::file_size( p ) ) / 1e6, runs );
      return p;
   }();
   return path;
}

const fs::path& log_80mb()
{
   static const fs::path path = [] {
      fs::path p = work_dir() / "ompl-80MB.log";
      const std::size_t runs = generate_megabytes( p, 80.0 );
      std::fprintf( stderr, "generated %s: %.1f MB, %zu runs\n", p.c_str(), double( fs::file_size( p ) ) / 1e6, runs );
      return p;
   }();
   return path;
}

const std::vector< fs::path >& eight_logs()
{
   static const std::vector< fs::path > logs = [] {
      std::vector< fs::path > out;
      for( int i = 0; i < 8; ++i ) {
         out.push_back( work_dir() / ( "part" + std::to_string( i ) + ".log" ) );
         generate_megabytes( out.back(), 2.5 );
         // Different content, so that none is skipped as a duplicate.
         std::ofstream( out.back(), std::ios::app ) << "\n";
         for( int k = 0; k < i; ++k ) {
            std::ofstream( out.back(), std::ios::app ) << "\n";
         }
      }
      return out;
   }();
   return logs;
}

void remove_db( const fs::path& db )
{
   for( const char* suffix : { "", "-journal", "-wal", "-shm" } ) {
      fs::remove( db.string() + suffix );
   }
}

struct process_result {
   int status = -1;
   double seconds = 0;
   double cpu_seconds = 0;
   long max_rss_kib = 0;
};

process_result run( const std::vector< std::string >& argv )
{
   std::vector< char* > args;
   for( const auto& a : argv ) {
      args.push_back( const_cast< char* >( a.c_str() ) );
   }
   args.push_back( nullptr );
   posix_spawn_file_actions_t actions;
   posix_spawn_file_actions_init( &actions );
   posix_spawn_file_actions_addopen( &actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0 );
   process_result r;
   const auto start = std::chrono::steady_clock::now();
   pid_t pid = 0;
   if( posix_spawn( &pid, args[ 0 ], &actions, nullptr, args.data(), environ ) != 0 ) {
      posix_spawn_file_actions_destroy( &actions );
      return r;
   }
   posix_spawn_file_actions_destroy( &actions );
   int status = 0;
   struct rusage usage{};
   ::wait4( pid, &status, 0, &usage );
   r.seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
   r.status = WIFEXITED( status ) ? WEXITSTATUS( status ) : -1;
   r.cpu_seconds = double( usage.ru_utime.tv_sec + usage.ru_stime.tv_sec ) + double( usage.ru_utime.tv_usec + usage.ru_stime.tv_usec ) / 1e6;
   r.max_rss_kib = usage.ru_maxrss;
   return r;
}

// Best (smallest) wall and CPU time of each contender, for the summary.
struct best {
   double seconds = 1e99;
   double cpu = 1e99;
};
std::map< std::string, best >& results()
{
   static std::map< std::string, best > r;
   return r;
}
// The reference's peak resident set on the 20 MB log (smallest of its runs).
long& reference_rss_kib()
{
   static long rss = 0;
   return rss;
}

void record( const std::string& name, double seconds, double cpu )
{
   auto& b = results()[ name ];
   b.seconds = std::min( b.seconds, seconds );
   b.cpu = std::min( b.cpu, cpu );
}

double process_cpu_seconds()
{
   struct rusage usage{};
   ::getrusage( RUSAGE_SELF, &usage );
   return double( usage.ru_utime.tv_sec + usage.ru_stime.tv_sec ) + double( usage.ru_utime.tv_usec + usage.ru_stime.tv_usec ) / 1e6;
}

void BM_benchlog_merge( benchmark::State& state )
{
   const fs::path log = log_20mb();
   const fs::path db = work_dir() / "benchlog.db";
   for( auto _ : state ) {
      state.PauseTiming();
      remove_db( db );
      state.ResumeTiming();
      const process_result r = run( { BENCHLOG_EXE, "merge", "-q", "-d", db.string(), log.string() } );
      if( r.status != 0 ) {
         state.SkipWithError( "benchlog merge failed" );
         return;
      }
      state.SetIterationTime( r.seconds );
      record( "benchlog", r.seconds, r.cpu_seconds );
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( fs::file_size( log ) ) );
}

void BM_reference( benchmark::State& state )
{
   if( !fs::exists( reference_script ) ) {
      state.SkipWithError( "ompl_benchmark_statistics is not installed (package ompl-demos)" );
      return;
   }
   const fs::path log = log_20mb();
   const fs::path db = work_dir() / "reference.db";
   for( auto _ : state ) {
      state.PauseTiming();
      remove_db( db );
      state.ResumeTiming();
      const process_result r = run( { "/usr/bin/python3", reference_script, "-d", db.string(), log.string() } );
      if( r.status != 0 ) {
         state.SkipWithError( "ompl_benchmark_statistics failed" );
         return;
      }
      state.SetIterationTime( r.seconds );
      record( "reference", r.seconds, r.cpu_seconds );
      reference_rss_kib() = reference_rss_kib() == 0 ? r.max_rss_kib : std::min( reference_rss_kib(), r.max_rss_kib );
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( fs::file_size( log ) ) );
}

// The rows of a log as text cells, held in memory before the clock starts.
struct table_rows {
   std::vector< std::string > columns;
   std::vector< std::vector< std::string_view > > rows;
   std::vector< std::size_t > run_of;   // progress: the row's run within its planner
};
struct planner_rows {
   table_rows runs;
   table_rows progress;
};
struct log_rows {
   std::string text;
   std::vector< planner_rows > planners;
};

std::string column_of( const benchlog::property_decl& p )
{
   std::istringstream words( p.name );
   std::string w;
   std::string out;
   while( words >> w ) {
      out += out.empty() ? w : "_" + w;
   }
   return out;
}

class collector : public benchlog::handler {
public:
   explicit collector( log_rows& out ) : m_out( out ) {}
   void on_planner_begin( const benchlog::planner_header& h ) override
   {
      m_out.planners.emplace_back();
      for( const auto& p : h.properties ) {
         m_out.planners.back().runs.columns.push_back( column_of( p ) );
      }
   }
   void on_run( const benchlog::run_view& row ) override { m_out.planners.back().runs.rows.emplace_back( row.cells->begin(), row.cells->end() ); }
   void on_progress_begin( const benchlog::progress_header& h ) override
   {
      for( const auto& p : h.properties ) {
         m_out.planners.back().progress.columns.push_back( column_of( p ) );
      }
   }
   void on_progress_run( const benchlog::progress_run_view& row ) override
   {
      for( const auto& sample : *row.samples ) {
         m_out.planners.back().progress.rows.emplace_back( sample.begin(), sample.end() );
         m_out.planners.back().progress.run_of.push_back( row.index );
      }
   }

private:
   log_rows& m_out;
};

const log_rows& rows_20mb()
{
   static const log_rows rows = [] {
      log_rows r;
      std::ifstream file( log_20mb(), std::ios::binary );
      std::stringstream buffer;
      buffer << file.rdbuf();
      r.text = buffer.str();
      collector c( r );
      benchlog::parse_string( r.text, "bench", c );
      return r;
   }();
   return rows;
}

void check( int rc, sqlite3* db )
{
   if( rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW ) {
      std::fprintf( stderr, "sqlite: %s\n", sqlite3_errmsg( db ) );
      std::exit( 1 );
   }
}

void bind_cell( sqlite3_stmt* s, int index, std::string_view cell )
{
   // The reference's NULLs; everything else as text, the column's affinity converts.
   if( cell.empty() || cell == "nan" || cell == "inf" ) {
      sqlite3_bind_null( s, index );
   }
   else {
      sqlite3_bind_text( s, index, cell.data(), int( cell.size() ), SQLITE_STATIC );
   }
}

// The floor: the same rows into the same schema with prepared statements in one
// transaction, the schema copied from a database benchlog built.
double bare_insert( const log_rows& rows, const fs::path& db_path, const fs::path& schema_from )
{
   std::vector< std::string > schema;
   {
      benchlog::sqlite::connection source( schema_from.string() );
      sqlite3_stmt* s = nullptr;
      sqlite3_prepare_v2( source.get(), "SELECT sql FROM sqlite_master WHERE sql NOT NULL AND type = 'table' AND name NOT LIKE 'sqlite%' ORDER BY rowid", -1, &s, nullptr );
      while( sqlite3_step( s ) == SQLITE_ROW ) {
         schema.emplace_back( reinterpret_cast< const char* >( sqlite3_column_text( s, 0 ) ) );
      }
      sqlite3_finalize( s );
   }
   remove_db( db_path );
   const auto start = std::chrono::steady_clock::now();
   sqlite3* db = nullptr;
   check( sqlite3_open( db_path.c_str(), &db ), db );
   check( sqlite3_exec( db, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr ), db );
   for( const auto& sql : schema ) {
      check( sqlite3_exec( db, sql.c_str(), nullptr, nullptr, nullptr ), db );
   }
   check( sqlite3_exec( db, "INSERT INTO experiments (name) VALUES ('bench'); INSERT INTO plannerConfigs (name, settings) VALUES ('p', '')", nullptr, nullptr, nullptr ), db );
   std::vector< sqlite3_int64 > run_ids;
   for( const auto& p : rows.planners ) {
      std::string sql = "INSERT INTO runs (experimentid, plannerid";
      std::string values = "?, ?";
      for( const auto& c : p.runs.columns ) {
         sql += ", \"" + c + "\"";
         values += ", ?";
      }
      sql += ") VALUES (" + values + ")";
      sqlite3_stmt* insert = nullptr;
      check( sqlite3_prepare_v2( db, sql.c_str(), -1, &insert, nullptr ), db );
      run_ids.clear();
      for( const auto& row : p.runs.rows ) {
         sqlite3_bind_int64( insert, 1, 1 );
         sqlite3_bind_int64( insert, 2, 1 );
         for( std::size_t j = 0; j < row.size(); ++j ) {
            bind_cell( insert, int( j + 3 ), row[ j ] );
         }
         check( sqlite3_step( insert ), db );
         sqlite3_reset( insert );
         run_ids.push_back( sqlite3_last_insert_rowid( db ) );
      }
      sqlite3_finalize( insert );
      if( p.progress.columns.empty() ) {
         continue;
      }
      sql = "INSERT OR IGNORE INTO progress (runid";
      values = "?";
      for( const auto& c : p.progress.columns ) {
         sql += ", \"" + c + "\"";
         values += ", ?";
      }
      sql += ") VALUES (" + values + ")";
      check( sqlite3_prepare_v2( db, sql.c_str(), -1, &insert, nullptr ), db );
      for( std::size_t i = 0; i < p.progress.rows.size(); ++i ) {
         const auto& row = p.progress.rows[ i ];
         sqlite3_bind_int64( insert, 1, run_ids[ p.progress.run_of[ i ] ] );
         for( std::size_t j = 0; j < row.size(); ++j ) {
            bind_cell( insert, int( j + 2 ), row[ j ] );
         }
         check( sqlite3_step( insert ), db );
         sqlite3_reset( insert );
      }
      sqlite3_finalize( insert );
   }
   check( sqlite3_exec( db, "COMMIT", nullptr, nullptr, nullptr ), db );
   sqlite3_close( db );
   return std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
}

void BM_bare_insert( benchmark::State& state )
{
   const log_rows& rows = rows_20mb();
   const fs::path templ = work_dir() / "template.db";
   if( !fs::exists( templ ) ) {
      run( { BENCHLOG_EXE, "merge", "-q", "-d", templ.string(), log_20mb().string() } );
   }
   const fs::path db = work_dir() / "bare.db";
   for( auto _ : state ) {
      const double cpu0 = process_cpu_seconds();
      const double seconds = bare_insert( rows, db, templ );
      state.SetIterationTime( seconds );
      record( "bare insert", seconds, process_cpu_seconds() - cpu0 );
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( fs::file_size( log_20mb() ) ) );
}

void BM_benchlog_merge_in_process( benchmark::State& state )
{
   const fs::path log = log_20mb();
   const fs::path db = work_dir() / "in-process.db";
   for( auto _ : state ) {
      remove_db( db );
      const auto start = std::chrono::steady_clock::now();
      const double cpu0 = process_cpu_seconds();
      benchlog::sqlite::connection c( db.string() );
      benchlog::sqlite::backend b( c );
      b.begin();
      b.ensure_schema();
      b.commit();
      const auto summary = benchlog::storage::merge_logs( b, { log.string() } );
      if( summary.merged != 1 ) {
         state.SkipWithError( "merge failed" );
         return;
      }
      const double seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
      state.SetIterationTime( seconds );
      record( "benchlog (in process)", seconds, process_cpu_seconds() - cpu0 );
   }
   state.SetBytesProcessed( std::int64_t( state.iterations() ) * std::int64_t( fs::file_size( log ) ) );
}

// Eight logs with one and two parser threads (plus the writer). With the database
// on tmpfs (second argument 1) the commits cost no disk flush, which shows the
// cores at work; on disk, each log's commit waits for fdatasync.
void BM_many_logs( benchmark::State& state )
{
   const auto& logs = eight_logs();
   const bool memory = state.range( 1 ) != 0;
   if( memory && !fs::is_directory( "/dev/shm" ) ) {
      state.SkipWithError( "no /dev/shm" );
      return;
   }
   const fs::path db = memory ? fs::path( "/dev/shm" ) / ( "benchlog-many-" + std::to_string( ::getpid() ) + ".db" ) : work_dir() / "many.db";
   const std::string jobs = std::to_string( state.range( 0 ) );
   for( auto _ : state ) {
      state.PauseTiming();
      remove_db( db );
      state.ResumeTiming();
      std::vector< std::string > argv = { BENCHLOG_EXE, "merge", "-q", "-j", jobs, "-d", db.string() };
      for( const auto& l : logs ) {
         argv.push_back( l.string() );
      }
      const process_result r = run( argv );
      if( r.status != 0 ) {
         state.SkipWithError( "benchlog merge failed" );
         return;
      }
      state.SetIterationTime( r.seconds );
      state.counters[ "cores_used" ] = r.cpu_seconds / r.seconds;
      record( "8 logs, -j " + jobs + ( memory ? ", tmpfs" : "" ), r.seconds, r.cpu_seconds );
   }
   remove_db( db );
}

BENCHMARK( BM_bare_insert )->UseManualTime()->Unit( benchmark::kMillisecond )->Iterations( 5 );
BENCHMARK( BM_benchlog_merge )->UseManualTime()->Unit( benchmark::kMillisecond )->Iterations( 5 );
BENCHMARK( BM_benchlog_merge_in_process )->UseManualTime()->Unit( benchmark::kMillisecond )->Iterations( 3 );
BENCHMARK( BM_reference )->UseManualTime()->Unit( benchmark::kMillisecond )->Iterations( 2 );
BENCHMARK( BM_many_logs )->Args( { 1, 0 } )->Args( { 2, 0 } )->Args( { 1, 1 } )->Args( { 2, 1 } )->UseManualTime()->Unit( benchmark::kMillisecond )->Iterations( 3 );

// Through /usr/bin/time: a child spawned by this (large) process would report
// this process's resident set, which Linux carries over into the child at exec.
long peak_rss_kib( const fs::path& log )
{
   const fs::path db = work_dir() / "rss.db";
   const fs::path report = work_dir() / "rss.txt";
   long best_rss = 0;
   for( int i = 0; i < 2; ++i ) {
      remove_db( db );
      long rss = 0;
      if( fs::exists( "/usr/bin/time" ) ) {
         run( { "/usr/bin/time", "-f", "%M", "-o", report.string(), BENCHLOG_EXE, "merge", "-q", "-d", db.string(), log.string() } );
         std::ifstream( report ) >> rss;
      }
      else {
         rss = run( { BENCHLOG_EXE, "merge", "-q", "-d", db.string(), log.string() } ).max_rss_kib;
      }
      best_rss = i == 0 ? rss : std::min( best_rss, rss );
   }
   return best_rss;
}

void summary()
{
   auto& r = results();
   std::printf( "\n== benchlog merge, issue 3 targets (best of the iterations above) ==\n" );
   std::printf( "%-24s %10s %10s\n", "", "wall s", "cpu s" );
   for( const auto& [ name, b ] : r ) {
      std::printf( "%-24s %10.3f %10.3f\n", name.c_str(), b.seconds, b.cpu );
   }
   if( r.count( "reference" ) && r.count( "benchlog" ) ) {
      std::printf( "reference / benchlog:     %.2fx wall, %.2fx cpu   (target: at least 4x)\n", r[ "reference" ].seconds / r[ "benchlog" ].seconds, r[ "reference" ].cpu / r[ "benchlog" ].cpu );
   }
   if( r.count( "bare insert" ) && r.count( "benchlog" ) ) {
      std::printf( "benchlog / bare insert:   %.2fx wall              (target: at most 1.5x)\n", r[ "benchlog" ].seconds / r[ "bare insert" ].seconds );
   }
   for( const char* where : { "", ", tmpfs" } ) {
      const std::string one = std::string( "8 logs, -j 1" ) + where;
      const std::string two = std::string( "8 logs, -j 2" ) + where;
      if( r.count( one ) && r.count( two ) ) {
         std::printf( "%-25s %.2fx wall; cores used (cpu/wall): %.2f with -j 1, %.2f with -j 2\n", ( one + " / -j 2:" ).c_str(), r[ one ].seconds / r[ two ].seconds, r[ one ].cpu / r[ one ].seconds, r[ two ].cpu / r[ two ].seconds );
      }
   }
   long small = 0;
   long large = 0;
   if( std::getenv( "BENCHLOG_MERGE_SKIP_RSS" ) == nullptr ) {
      small = peak_rss_kib( log_20mb() );
      large = peak_rss_kib( log_80mb() );
      std::printf( "peak RSS: %.1f MiB (%.0f MB log), %.1f MiB (%.0f MB log): +%.1f MiB   (target: under +16 MiB)\n", double( small ) / 1024, double( fs::file_size( log_20mb() ) ) / 1e6, double( large ) / 1024, double( fs::file_size( log_80mb() ) ) / 1e6, double( large - small ) / 1024 );
   }

   // For bench/run_all.sh: TABLE|<job>|<benchlog>|<reference or floor>|<ratio>.
   const double mb = double( fs::file_size( log_20mb() ) ) / 1e6;
   if( r.count( "reference" ) && r.count( "benchlog" ) ) {
      std::printf( "TABLE|merge one %.0f MB log, wall|%.3f s|%.3f s|%.1fx\n", mb, r[ "benchlog" ].seconds, r[ "reference" ].seconds, r[ "reference" ].seconds / r[ "benchlog" ].seconds );
      std::printf( "TABLE|merge one %.0f MB log, CPU|%.3f s|%.3f s|%.1fx\n", mb, r[ "benchlog" ].cpu, r[ "reference" ].cpu, r[ "reference" ].cpu / r[ "benchlog" ].cpu );
   }
   if( r.count( "bare insert" ) && r.count( "benchlog" ) ) {
      std::printf( "TABLE|merge one %.0f MB log vs the bare-insert floor (SQLite alone), wall|%.3f s|%.3f s floor|%.2fx the floor\n", mb, r[ "benchlog" ].seconds, r[ "bare insert" ].seconds, r[ "benchlog" ].seconds / r[ "bare insert" ].seconds );
   }
   if( small > 0 ) {
      if( reference_rss_kib() > 0 ) {
         std::printf( "TABLE|merge peak memory (RSS), %.0f MB log|%.0f MiB|%.0f MiB|%.1fx less\n", mb, double( small ) / 1024, double( reference_rss_kib() ) / 1024, double( reference_rss_kib() ) / double( small ) );
      }
      else {
         std::printf( "TABLE|merge peak memory (RSS), %.0f MB log|%.0f MiB|-|-\n", mb, double( small ) / 1024 );
      }
      std::printf( "TABLE|merge peak memory (RSS), %.0f MB log (4x larger)|%.0f MiB|-|+%.1f MiB for 4x the log\n", double( fs::file_size( log_80mb() ) ) / 1e6, double( large ) / 1024, double( large - small ) / 1024 );
   }
   std::fflush( stdout );
}

}  // namespace

int main( int argc, char** argv )
{
   benchmark::Initialize( &argc, argv );
   if( benchmark::ReportUnrecognizedArguments( argc, argv ) ) {
      return 1;
   }
   benchmark::RunSpecifiedBenchmarks();
   summary();
   benchmark::Shutdown();
   if( std::getenv( "BENCHLOG_MERGE_KEEP" ) == nullptr ) {
      std::error_code ec;
      fs::remove_all( work_dir(), ec );
   }
   return 0;
}
