// Injected faults around `benchlog merge` and `benchlog migrate`, run as separate
// processes (a crash or a hang is an outcome here, not the end of the test):
// damaged logs, SIGKILL in the middle of a large merge, read-only files and
// folders, corrupt database files, a full disk. Whatever happens, the database
// passes PRAGMA integrity_check and holds each log whole or not at all.
#include <gtest/gtest.h>

#include <signal.h>
#include <sqlite3.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "benchlog/validator.hpp"
#include "damage.hpp"
#include "process.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using benchlog::test::slurp;

// In $TMPDIR, not /dev/shm: the read-only tests need chattr, which tmpfs lacks.
using benchlog::test::temp_dir;

void write_file( const fs::path& p, const std::string& text )
{
   std::ofstream( p, std::ios::binary ) << text;
}

constexpr int timed_out = -2;
constexpr int crashed = -3;

// benchlog ARGS..., stdout and stderr into `log`; its $TMPDIR is the folder "tmp" beside
// `log`, so that what a killed merge leaves (its temporary copy) goes with the test's folder.
std::vector< std::string > benchlog_argv( const std::vector< std::string >& args, const fs::path& log, benchlog::test::process_options& o )
{
   const fs::path tmp = log.parent_path() / "tmp";
   fs::create_directories( tmp );
   o.env = { "TMPDIR=" + tmp.string() };
   o.merge_stderr = true;
   std::vector< std::string > argv{ benchlog::test::benchlog_exe().string() };
   argv.insert( argv.end(), args.begin(), args.end() );
   return argv;
}

// Started, not waited for.
pid_t start( const std::vector< std::string >& args, const fs::path& log )
{
   benchlog::test::process_options o;
   const auto argv = benchlog_argv( args, log, o );
   return benchlog::test::spawn( argv, log, {}, o );
}

// The exit code, `crashed` for a signal, `timed_out` (after killing it) for a hang.
int run( const std::vector< std::string >& args, const fs::path& log, std::chrono::milliseconds limit = std::chrono::seconds( 60 ) )
{
   benchlog::test::process_options o;
   const auto argv = benchlog_argv( args, log, o );
   o.timeout_seconds = std::chrono::duration< double >( limit ).count();
   const auto r = benchlog::test::run( argv, o );
   write_file( log, r.out );
   return r.timed_out ? timed_out : r.status < 0 || r.signal != 0 ? crashed : r.status;
}

// Every table's row count and the benchlog_logs rows, read-only: what "no trace" compares.
struct snapshot {
   std::map< std::string, long long > rows;
   std::vector< std::string > logs;
   std::string integrity;
   bool operator==( const snapshot& o ) const { return rows == o.rows && logs == o.logs; }
};

snapshot take_snapshot( const fs::path& db )
{
   snapshot s;
   sqlite3* c = nullptr;
   // Read-write (never create): after a SIGKILL the next connection rolls the hot journal back, as any reader would.
   const int flags = fs::exists( db ) && ( fs::status( db ).permissions() & fs::perms::owner_write ) != fs::perms::none ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
   if( sqlite3_open_v2( db.c_str(), &c, flags, nullptr ) != SQLITE_OK ) {
      s.integrity = "cannot open";
      sqlite3_close( c );
      return s;
   }
   auto each = [ & ]( const std::string& sql, auto&& f ) {
      sqlite3_stmt* st = nullptr;
      if( sqlite3_prepare_v2( c, sql.c_str(), -1, &st, nullptr ) != SQLITE_OK ) {
         s.integrity += std::string( " prepare failed: " ) + sqlite3_errmsg( c );
         return;
      }
      while( sqlite3_step( st ) == SQLITE_ROW ) {
         f( st );
      }
      sqlite3_finalize( st );
   };
   auto text = []( sqlite3_stmt* st, int i ) {
      const auto* t = sqlite3_column_text( st, i );
      return t == nullptr ? std::string( "NULL" ) : std::string( reinterpret_cast< const char* >( t ) );
   };
   each( "PRAGMA integrity_check", [ & ]( sqlite3_stmt* st ) { s.integrity += text( st, 0 ); } );
   std::vector< std::string > tables;
   each( "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", [ & ]( sqlite3_stmt* st ) { tables.push_back( text( st, 0 ) ); } );
   for( const auto& t : tables ) {
      each( "SELECT count(*) FROM \"" + t + "\"", [ & ]( sqlite3_stmt* st ) { s.rows[ t ] = sqlite3_column_int64( st, 0 ); } );
      if( t == "benchlog_logs" ) {
         each( "SELECT * FROM benchlog_logs ORDER BY 1", [ & ]( sqlite3_stmt* st ) {
            std::string row;
            for( int i = 0; i < sqlite3_column_count( st ); ++i ) {
               row += text( st, i ) + "|";
            }
            s.logs.push_back( row );
         } );
      }
   }
   sqlite3_close( c );
   return s;
}

// A valid log with `runs` runs of one planner: large enough to take a while to merge.
std::string big_log( std::size_t runs, const std::string& name = "big" )
{
   std::string text = "Experiment " + name + "\nRunning on faulthost\nStarting at 2026-12-13T03:00:00.000000\n<<<|\n|>>>\n"
                      "5 seconds per run\n1 seconds spent to collect the data\n1 planners\ngeometric_RRT\n0 common properties\n"
                      "3 properties for each run\nsolved BOOLEAN\ntime REAL\nmemory INTEGER\n" +
                      std::to_string( runs ) + " runs\n";
   for( std::size_t i = 0; i < runs; ++i ) {
      text += std::to_string( i % 2 ) + "; 0." + std::to_string( 100000 + i ) + "; " + std::to_string( i * 7 ) + "; \n";
   }
   return text + ".\n";
}

std::vector< std::string > seed_logs()
{
   std::vector< std::string > out;
   for( const auto& f : benchlog::test::files_in( benchlog::test::fixtures_dir() / "valid", ".log" ) ) {
      out.push_back( slurp( f ) );
   }
   return out;
}

// A database holding one good log.
void make_good_database( const temp_dir& dir, const fs::path& db )
{
   write_file( dir / "good.log", big_log( 50, "good" ) );
   ASSERT_EQ( run( { "merge", "-q", "-d", db.string(), ( dir / "good.log" ).string() }, dir / "good.out" ), 0 ) << slurp( dir / "good.out" );
}

bool is_root() { return ::geteuid() == 0; }

// Under the sanitizers every process is several times slower: fewer rounds there.
constexpr bool sanitized = benchlog::test::under_address_sanitizer;

}  // namespace

// (a) Damaged logs merged one by one into a database that already holds a good log.
TEST( merge_faults, damaged_logs_merge_whole_or_not_at_all )
{
   const auto seeds = seed_logs();
   ASSERT_FALSE( seeds.empty() );
   temp_dir dir;
   const fs::path db = dir / "target.db";
   make_good_database( dir, db );
   std::mt19937_64 rng( 7001 );
   const int rounds = sanitized ? 60 : 250;
   int merged = 0;
   int rejected = 0;
   for( int round = 0; round < rounds; ++round ) {
      std::string what;
      const std::string damaged = benchlog::test::damage( seeds[ std::size_t( round ) % seeds.size() ], rng, what );
      const fs::path log = dir / "damaged.log";
      write_file( log, damaged );
      const snapshot before = take_snapshot( db );
      // --allow-duplicates: damage that changes nothing must still merge, not be skipped.
      const int code = run( { "merge", "-q", "--allow-duplicates", "-d", db.string(), log.string() }, dir / "out", std::chrono::seconds( 30 ) );
      ASSERT_TRUE( code == 0 || code == 1 ) << "round " << round << " (" << what << "): exit " << code << "\n"
                                            << slurp( dir / "out" ).substr( 0, 2000 );
      const snapshot after = take_snapshot( db );
      ASSERT_EQ( after.integrity, "ok" ) << "round " << round << " (" << what << ")";
      if( code == 0 ) {
         ++merged;
         // One experiment more (benchlog_logs keeps one row per content hash, and
         // --allow-duplicates may merge content an earlier round produced too).
         EXPECT_EQ( after.rows.at( "experiments" ), before.rows.at( "experiments" ) + 1 ) << "round " << round << " (" << what << "): exit 0 without a new experiment\n"
                                                                << slurp( dir / "out" ).substr( 0, 2000 ) << "\n--- log:\n"
                                                                << damaged.substr( 0, 2000 );
      }
      else {
         ++rejected;
         ASSERT_TRUE( after == before ) << "round " << round << " (" << what << "): a rejected log left a trace";
      }
   }
   EXPECT_GT( merged, 0 );
   EXPECT_GT( rejected, rounds / 4 );
   std::cout << "[ faults   ] " << rounds << " damaged logs merged: " << merged << " merged, " << rejected << " rejected, no trace of any rejected one\n";
}

// (a') Damaged logs through `benchlog validate` as a process: exit 0 or 1 only (no
// signal, no hang), and the verdict of the validator in process.
TEST( merge_faults, damaged_logs_through_validate )
{
   const auto seeds = seed_logs();
   ASSERT_FALSE( seeds.empty() );
   temp_dir dir;
   std::mt19937_64 rng( 7002 );
   const int rounds = sanitized ? 60 : 200;
   int valid = 0;
   for( int round = 0; round < rounds; ++round ) {
      std::string what;
      const std::string damaged = benchlog::test::damage( seeds[ std::size_t( round ) % seeds.size() ], rng, what );
      const fs::path log = dir / "damaged.log";
      write_file( log, damaged );
      const int code = run( { "validate", "-q", log.string() }, dir / "out", std::chrono::seconds( 30 ) );
      ASSERT_TRUE( code == 0 || code == 1 ) << "round " << round << " (" << what << "): exit " << code << "\n"
                                            << slurp( dir / "out" ).substr( 0, 2000 );
      const bool in_process = benchlog::validate_file( log.string() ).valid();
      ASSERT_EQ( code == 0, in_process ) << "round " << round << " (" << what << "): exit " << code << " but the validator in process says " << ( in_process ? "valid" : "invalid" );
      valid += code == 0 ? 1 : 0;
   }
   EXPECT_GT( valid, 0 );
   EXPECT_LT( valid, rounds * 3 / 4 );
   std::cout << "[ faults   ] " << rounds << " damaged logs validated as processes: " << valid << " valid, " << rounds - valid << " invalid\n";
}

// (b) SIGKILL in the middle of a large merge: the log is in the database whole or not at all.
TEST( merge_faults, sigkill_during_a_large_merge )
{
   temp_dir dir;
   const fs::path db = dir / "target.db";
   make_good_database( dir, db );
   const snapshot before = take_snapshot( db );
   const std::size_t runs = 100000;
   write_file( dir / "big.log", big_log( runs ) );
   int killed_midway = 0;
   for( const int delay_ms : { 5, 20, 60, 150, 300 } ) {
      const pid_t pid = start( { "merge", "-q", "-d", db.string(), ( dir / "big.log" ).string() }, dir / "out" );
      // Never kill( -1 ): that is every process the user may signal.
      ASSERT_GT( pid, 0 ) << "cannot start " << benchlog::test::benchlog_exe();
      std::this_thread::sleep_for( std::chrono::milliseconds( delay_ms ) );
      ::kill( pid, SIGKILL );
      const int status = benchlog::test::wait_for( pid );
      const int code = status < 0 || status > 128 ? crashed : status;
      const snapshot after = take_snapshot( db );
      ASSERT_EQ( after.integrity, "ok" ) << "killed after " << delay_ms << " ms";
      if( after == before ) {
         ++killed_midway;
         EXPECT_EQ( code, crashed );
      }
      else {
         // It finished before the signal: then all of it is there.
         EXPECT_EQ( after.logs.size(), before.logs.size() + 1 );
         EXPECT_EQ( after.rows.at( "runs" ), before.rows.at( "runs" ) + static_cast< long long >( runs ) );
         break;
      }
   }
   EXPECT_GT( killed_midway, 0 ) << "every merge finished before SIGKILL: the log is too small to test this";
   // The database still takes the log afterwards, whole.
   ASSERT_EQ( run( { "merge", "-q", "-d", db.string(), ( dir / "big.log" ).string() }, dir / "out" ), 0 ) << slurp( dir / "out" );
   const snapshot done = take_snapshot( db );
   EXPECT_EQ( done.integrity, "ok" );
   EXPECT_EQ( done.rows.at( "runs" ), before.rows.at( "runs" ) + static_cast< long long >( runs ) );
   std::cout << "[ faults   ] SIGKILL: " << killed_midway << " merges killed midway, database intact each time\n";
}

// (c) A read-only database file and a read-only folder. Root ignores permission
// bits, so as root the file is made immutable with chattr +i instead (skipped
// where the file system does not support it).
TEST( merge_faults, read_only_database_and_folder )
{
   temp_dir dir;
   const fs::path db = dir / "target.db";
   make_good_database( dir, db );
   const std::string original = slurp( db );
   write_file( dir / "new.log", big_log( 20, "new" ) );
   bool immutable = false;
   if( is_root() ) {
      if( benchlog::test::run( { "chattr", "+i", db.string() } ).status != 0 ) {
         GTEST_SKIP() << "running as root (permissions are ignored) and chattr +i is not supported here";
      }
      immutable = true;
   }
   else {
      fs::permissions( db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read );
   }
   const int code = run( { "merge", "-q", "-d", db.string(), ( dir / "new.log" ).string() }, dir / "out" );
   const std::string out = slurp( dir / "out" );
   if( immutable ) {
      benchlog::test::run( { "chattr", "-i", db.string() } );
   }
   EXPECT_EQ( code, 3 ) << out;
   EXPECT_NE( out.find( "error" ), std::string::npos ) << out;
   EXPECT_EQ( slurp( db ), original ) << "a read-only database was changed";
   EXPECT_EQ( take_snapshot( db ).integrity, "ok" );

   // A read-only folder: a new database cannot be created in it (as root: an immutable folder).
   const fs::path folder = dir / "ro";
   fs::create_directory( folder );
   if( is_root() ) {
      if( benchlog::test::run( { "chattr", "+i", folder.string() } ).status != 0 ) {
         return;
      }
   }
   else {
      fs::permissions( folder, fs::perms::owner_read | fs::perms::owner_exec );
   }
   const int code2 = run( { "merge", "-q", "-d", ( folder / "new.db" ).string(), ( dir / "new.log" ).string() }, dir / "out" );
   const std::string out2 = slurp( dir / "out" );
   const bool created = fs::exists( folder / "new.db" );
   if( is_root() ) {
      benchlog::test::run( { "chattr", "-i", folder.string() } );
   }
   EXPECT_EQ( code2, 3 ) << out2;
   EXPECT_FALSE( created );
}

// (d) Files that are not databases, given to merge and migrate: a clear error,
// exit 3, and the file exactly as it was.
TEST( merge_faults, corrupt_database_files_are_refused_and_left_alone )
{
   temp_dir dir;
   const fs::path good = dir / "good.db";
   make_good_database( dir, good );
   const std::string real = slurp( good );
   std::mt19937_64 rng( 42 );
   std::string random_bytes( 65536, '\0' );
   for( auto& c : random_bytes ) {
      c = char( rng() % 256 );
   }
   std::string flipped = real;   // a real database with its header and some pages damaged
   for( std::size_t i = 0; i < 100 && flipped.size() > 100; ++i ) {
      flipped[ i < 16 ? 16 + rng() % 84 : 100 + rng() % ( flipped.size() - 100 ) ] = char( rng() % 256 );
   }
   const std::vector< std::pair< std::string, std::string > > cases = {
      { "random bytes", random_bytes },
      { "truncated database", real.substr( 0, real.size() / 3 ) },
      { "truncated to the header", real.substr( 0, 100 ) },
      { "damaged pages", flipped },
      { "a text file", "this is not a database\nbut a text file\n" },
      { "a benchmark log", big_log( 3 ) },
   };
   write_file( dir / "new.log", big_log( 20, "new" ) );
   int refused = 0;
   int exit1 = 0;
   int exit3 = 0;
   for( const auto& [ what, content ] : cases ) {
      const fs::path db = dir / "corrupt.db";
      write_file( db, content );
      for( const std::vector< std::string >& args : { std::vector< std::string >{ "merge", "-q", "-d", db.string(), ( dir / "new.log" ).string() },
                                                       std::vector< std::string >{ "migrate", db.string() } } ) {
         const int code = run( args, dir / "out" );
         const std::string out = slurp( dir / "out" );
         EXPECT_NE( code, crashed ) << what << ", " << args[ 0 ] << ": " << out;
         EXPECT_NE( code, timed_out ) << what << ", " << args[ 0 ];
         // spec/database.md: 1 for a file that is not an SQLite database (header), 3 for a damaged one.
         EXPECT_TRUE( code == 1 || code == 3 ) << what << ", " << args[ 0 ] << ": exit " << code << "\n" << out;
         EXPECT_NE( out.find( "error" ), std::string::npos ) << what << ", " << args[ 0 ] << ": " << out;
         EXPECT_EQ( slurp( db ), content ) << what << ", " << args[ 0 ] << ": the file was changed";
         EXPECT_FALSE( fs::exists( db.string() + "-journal" ) ) << what << ", " << args[ 0 ];
         refused += code == 1 || code == 3 ? 1 : 0;
         ( code == 1 ? exit1 : exit3 ) += 1;
      }
   }
   std::cout << "[ faults   ] corrupt databases: " << refused << " of " << 2 * cases.size() << " merge/migrate runs refused (" << exit1 << " exit 1, " << exit3 << " exit 3), files unchanged\n";
}

// (e) A full disk: the database on a tiny tmpfs (root only; skipped where mount fails).
TEST( merge_faults, disk_full_leaves_the_database_as_it_was )
{
   temp_dir dir;
   const fs::path mnt = dir / "tiny";
   fs::create_directory( mnt );
   if( !is_root() || ::mount( "tmpfs", mnt.c_str(), "tmpfs", 0, "size=256k" ) != 0 ) {
      GTEST_SKIP() << "needs root and a tmpfs mount for a full disk";
   }
   struct unmount {
      fs::path p;
      ~unmount() { ::umount2( p.c_str(), MNT_DETACH ); }
   } guard{ mnt };
   const fs::path db = mnt / "target.db";
   write_file( dir / "good.log", big_log( 50, "good" ) );
   ASSERT_EQ( run( { "merge", "-q", "-d", db.string(), ( dir / "good.log" ).string() }, dir / "out" ), 0 ) << slurp( dir / "out" );
   const snapshot before = take_snapshot( db );
   const std::string original = slurp( db );
   write_file( dir / "big.log", big_log( 20000 ) );
   const int code = run( { "merge", "-q", "-d", db.string(), ( dir / "big.log" ).string() }, dir / "out" );
   const std::string out = slurp( dir / "out" );
   EXPECT_EQ( code, 3 ) << out;
   EXPECT_NE( out.find( "error" ), std::string::npos ) << out;
   const snapshot after = take_snapshot( db );
   EXPECT_EQ( after.integrity, "ok" );
   EXPECT_TRUE( after == before ) << "a merge that hit a full disk left a trace";
   EXPECT_EQ( slurp( db ), original );
   std::cout << "[ faults   ] disk full (256 KiB tmpfs): exit " << code << ", database unchanged\n";
}
