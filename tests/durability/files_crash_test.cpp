// Power cuts and full disks during the commands that write plain files (issue 25):
// convert -o, export to files, report -o, benchlog-produce -o, Python's
// LogWriter.write and convert(output=). Each writes a temporary file, syncs it,
// renames it over the target and syncs the directory. The simulator
// (crash_preload.cpp) crashes after each of the run's events (writes, syncs,
// renames, unlinks, directory syncs, the exit) in each mode; the target must then be
// the old file or the complete new one, never a mixture, an empty file or missing
// when an old one was there, and after the exit (the command had said it was done)
// the new one.
// The disk-full tests run the commands on a tmpfs of a few KiB (root only, skipped
// where mount fails): a clear error, exit 3, the old target as it was, no temporary
// file left.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <functional>
#include <sstream>

#include "crash_sweep.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
namespace t = benchlog::test;

using scratch = t::memory_dir;

const std::string old_content = "the old file, which must survive until the new one is complete\n";

std::string corpus_log( const char* name ) { return ( t::shared_dir() / "corpus" / "public" / name ).string(); }
const char* const small_log = "benninge__moveit_benchmarks__PR2__tunnel__weights_1_10__run1__pr2_tunnel.1.log";

struct file_case {
   std::string name;
   std::function< std::vector< std::string >( const fs::path& dir ) > command;   // writes dir/<targets>
   std::vector< std::string > targets;
   std::vector< std::string > env;
   bool deterministic = true;   // false: the new content differs per run (times); checked by validation
};

std::vector< std::string > benchlog_command( std::vector< std::string > args )
{
   args.insert( args.begin(), t::benchlog_exe().string() );
   return args;
}

bool valid_log( const std::string& content, const fs::path& scratch_dir )
{
   const fs::path p = scratch_dir / "candidate.log";
   std::ofstream( p, std::ios::binary ) << content;
   return !content.empty() && t::run_process( benchlog_command( { "validate", p.string() } ), {}, scratch_dir / "validate.out" ) == 0;
}

void sweep_file( const file_case& fc )
{
   const std::uint64_t seed = t::sweep_seed();
   scratch root;
   auto fresh = [ & ]( const std::string& name ) {
      const fs::path d = root / name;
      fs::remove_all( d );
      fs::create_directory( d );
      for( const auto& target : fc.targets ) {
         std::ofstream( d / target, std::ios::binary ) << old_content;
      }
      return d;
   };
   const fs::path traced = fresh( "traced" );
   const fs::path trace_file = root / "trace";
   ASSERT_EQ( t::run_process( fc.command( traced ), t::joined( t::crash_env( traced, 0, "drop", seed, trace_file ), fc.env ), root / "out" ), 0 ) << t::slurp( root / "out" );
   const t::trace tr = t::read_trace( trace_file );
   std::map< std::string, std::string > fresh_content;
   for( const auto& target : fc.targets ) {
      fresh_content[ target ] = t::slurp( traced / target );
      ASSERT_NE( fresh_content[ target ], old_content ) << target << " was not written";
   }
   // Few events each: every one in every mode, but a sample of a long run (produce).
   std::vector< t::crash_point > points;
   for( std::uint64_t at = 1; at <= tr.events + 1; ++at ) {
      for( const char* m : t::crash_modes ) {
         points.push_back( { at, m } );
      }
   }
   if( points.size() > 48 && !t::full_sweep() ) {
      points = t::crash_points( tr, 16, seed ^ std::hash< std::string >()( fc.name ) );
   }
   int failures = 0, checked = 0;
   for( const auto& p : points ) {
      const fs::path dir = fresh( "crashed" );
      const int code = t::run_process( fc.command( dir ), t::joined( t::crash_env( dir, p.at, p.mode, seed ), fc.env ), root / "out" );
      const std::string where = fc.name + ": crash after event " + std::to_string( p.at ) + " of " + std::to_string( tr.events + 1 ) + " (" + p.mode +
                                ", BENCHLOG_DURABILITY_SEED=" + std::to_string( seed ) + ")";
      if( code != t::power_cut_exit ) {
         ADD_FAILURE() << where << ": exit " << code << "\n" << t::slurp( root / "out" );
         continue;
      }
      ++checked;
      const bool done = p.at == tr.events + 1;
      for( const auto& target : fc.targets ) {
         const bool exists = fs::exists( dir / target );
         const std::string now = exists ? t::slurp( dir / target ) : std::string();
         const bool is_new = exists && ( fc.deterministic ? now == fresh_content[ target ] : valid_log( now, root.path() ) );
         const bool is_old = exists && now == old_content;
         if( !( is_new || ( is_old && !done ) ) ) {
            ++failures;
            if( failures <= 5 ) {
               ADD_FAILURE() << where << ": " << target << " is "
                             << ( !exists ? "missing" : now.empty() ? "empty" : is_old ? "the old file though the command had finished" : "neither the old file nor the new one" ) << " ("
                             << now.size() << " bytes)";
            }
         }
      }
   }
   std::cout << "[durability] " << fc.name << ": " << tr.events << " events + exit, " << checked << " crash points (drop, keep, torn), seed " << seed
             << ": " << ( failures == 0 ? std::string( "always the old or the new file" ) : std::to_string( failures ) + " failed" ) << "\n";
   EXPECT_EQ( failures, 0 );
}

class files_crash : public ::testing::Test {
protected:
   void SetUp() override
   {
      BENCHLOG_NEED_SIMULATOR();
   }
};

// A database of two corpus logs (export, report), made once.
const fs::path& small_database()
{
   static scratch dir;
   static const fs::path db = [] {
      const fs::path p = dir / "small.db";
      if( t::run_process( benchlog_command( { "merge", "-q", "-d", p.string(), corpus_log( small_log ),
                                              corpus_log( "benninge__moveit_benchmarks__PR2__bookshelves__weights_1_10__run1__pr2_bookshelves.1.log" ) } ),
                          {}, dir / "out" ) != 0 ) {
         throw std::runtime_error( "cannot make the database: " + t::slurp( dir / "out" ) );
      }
      return p;
   }();
   return db;
}

}  // namespace

TEST_F( files_crash, convert_output )
{
   sweep_file( { "convert --to json -o", []( const fs::path& d ) { return benchlog_command( { "convert", corpus_log( small_log ), "--to", "json", "-o", ( d / "out.json" ).string() } ); },
                 { "out.json" }, {} } );
}

TEST_F( files_crash, export_to_files )
{
   sweep_file( { "export --to csv -o DIR",
                 []( const fs::path& d ) { return benchlog_command( { "export", small_database().string(), "--to", "csv", "-o", d.string() } ); },
                 { "runs.csv", "experiments.csv" }, {} } );
}

TEST_F( files_crash, report_output )
{
   sweep_file( { "report -o", []( const fs::path& d ) { return benchlog_command( { "report", small_database().string(), "-o", ( d / "report.html" ).string() } ); },
                 { "report.html" }, {} } );
}

#ifdef BENCHLOG_PRODUCE_EXE
TEST_F( files_crash, produce_output )
{
   file_case fc{ "benchlog-produce -o",
                 []( const fs::path& d ) {
                    return std::vector< std::string >{ BENCHLOG_PRODUCE_EXE, "-p", "RRTConnect", "-n", "1", "-t", "0.05", "-s", "7", "-o", ( d / "produced.log" ).string() };
                 },
                 { "produced.log" }, {} };
   fc.deterministic = false;
   sweep_file( fc );
}
#endif

#ifdef BENCHLOG_PYTHON_DIR
TEST_F( files_crash, python_log_writer_and_convert )
{
   const std::vector< std::string > env{ std::string( "PYTHONPATH=" ) + BENCHLOG_PYTHON_DIR, "PYTHONDONTWRITEBYTECODE=1" };
   sweep_file( { "Python LogWriter.write",
                 []( const fs::path& d ) {
                    return std::vector< std::string >{ BENCHLOG_PYTHON3, "-c",
                                                       "import sys, benchlog\n"
                                                       "w = benchlog.LogWriter('durability').set_date('2026-12-22 08:00:00').set_host('h').set_total_time(1.5)\n"
                                                       "p = w.add_planner('p')\n"
                                                       "for k in range(50): p.add_run({'time': 0.5 + k, 'solved': True})\n"
                                                       "w.write(sys.argv[1])\n",
                                                       ( d / "written.log" ).string() };
                 },
                 { "written.log" }, env } );
   sweep_file( { "Python convert(output=)",
                 []( const fs::path& d ) {
                    return std::vector< std::string >{ BENCHLOG_PYTHON3, "-c", "import sys, benchlog; benchlog.convert(sys.argv[1], to='csv', output=sys.argv[2])",
                                                       corpus_log( small_log ), ( d / "runs.csv" ).string() };
                 },
                 { "runs.csv" }, env } );
}
#endif

// ---- disk full -------------------------------------------------------------

namespace {

// A tmpfs of `size` mounted on dir/full for the test's life; empty path when the
// machine does not allow it.
struct tiny_disk {
   fs::path path;
   explicit tiny_disk( const fs::path& under, const char* size )
   {
      const fs::path mnt = under / "full";
      fs::create_directory( mnt );
      if( ::geteuid() == 0 && ::mount( "tmpfs", mnt.c_str(), "tmpfs", 0, ( std::string( "size=" ) + size ).c_str() ) == 0 ) {
         path = mnt;
      }
   }
   ~tiny_disk()
   {
      if( !path.empty() ) {
         ::umount2( path.c_str(), MNT_DETACH );
      }
   }
};

std::set< std::string > names_in( const fs::path& dir )
{
   std::set< std::string > out;
   for( const auto& e : fs::directory_iterator( dir ) ) {
      out.insert( e.path().filename().string() );
   }
   return out;
}

// Runs the command on the full disk: exit 3 with an error, the target as before, no
// file more.
void check_disk_full( const std::string& what, const std::vector< std::string >& argv, const fs::path& target, const fs::path& scratch_dir )
{
   const std::string before = fs::exists( target ) ? t::slurp( target ) : std::string( "(none)" );
   const std::set< std::string > names = names_in( target.parent_path() );
   const int code = t::run_process( argv, {}, scratch_dir / "full.out" );
   const std::string out = t::slurp( scratch_dir / "full.out" );
   EXPECT_EQ( code, 3 ) << what << ": " << out;
   EXPECT_NE( out.find( "error" ), std::string::npos ) << what << ": " << out;
   EXPECT_EQ( fs::exists( target ) ? t::slurp( target ) : std::string( "(none)" ), before ) << what << ": the target changed";
   EXPECT_EQ( names_in( target.parent_path() ), names ) << what << ": a file was left behind";
   const std::size_t last = out.rfind( "benchlog " );   // the command's own error line
   const std::string line = last == std::string::npos ? out.substr( 0, out.find( '\n' ) ) : out.substr( last, out.find( '\n', last ) - last );
   std::cout << "[durability] disk full: " << what << ": exit " << code << ", " << line << "\n";
}

}  // namespace

TEST( disk_full, merge_export_convert_keep_the_old_state )
{
   if( !t::have_shared_corpus() ) {
      GTEST_SKIP() << "no ../shared/corpus";
   }
   t::temp_dir dir;
   const tiny_disk disk( dir.path(), "96k" );
   if( disk.path.empty() ) {
      GTEST_SKIP() << "needs root and a tmpfs mount for a full disk";
   }
   const fs::path db = disk.path / "target.db";
   ASSERT_EQ( t::run_process( benchlog_command( { "merge", "-q", "-d", db.string(), corpus_log( small_log ) } ), {}, dir / "out" ), 0 ) << t::slurp( dir / "out" );
   // Fill the rest of the disk but a few KiB.
   {
      std::ofstream filler( disk.path / "filler", std::ios::binary );
      const std::string block( 4096, 'x' );
      while( filler.write( block.data(), block.size() ) && filler.flush() ) {
      }
   }
   fs::resize_file( disk.path / "filler", fs::file_size( disk.path / "filler" ) - 12 * 1024 );
   std::vector< std::string > logs;
   for( const auto& f : t::files_in( t::shared_dir() / "corpus" / "public", ".log" ) ) {
      logs.push_back( f.string() );
   }
   check_disk_full( "merge", benchlog_command( [ & ] {
                       std::vector< std::string > a{ "merge", "-q", "-d", db.string() };
                       a.insert( a.end(), logs.begin(), logs.end() );
                       return a;
                    }() ),
                    db, dir.path() );
   std::ofstream( disk.path / "old.json" ) << old_content;
   check_disk_full( "convert -o",
                    benchlog_command( { "convert", ( t::shared_dir() / "corpus" / "public" / "FraPis23__OCTOMAPPathPlanning__benchmark.log" ).string(), "--to", "json", "-o",
                                        ( disk.path / "old.json" ).string() } ),
                    disk.path / "old.json", dir.path() );
   const fs::path big_db = dir / "big.db";
   ASSERT_EQ( t::run_process( benchlog_command( { "merge", "-q", "-d", big_db.string(), logs[ 0 ], logs[ 1 ], logs[ 2 ] } ), {}, dir / "out" ), 0 );
   fs::create_directory( disk.path / "export" );
   std::ofstream( disk.path / "export" / "runs.csv" ) << old_content;
   check_disk_full( "export --to csv", benchlog_command( { "export", big_db.string(), "--to", "csv", "-o", ( disk.path / "export" ).string() } ),
                    disk.path / "export" / "runs.csv", dir.path() );
}
