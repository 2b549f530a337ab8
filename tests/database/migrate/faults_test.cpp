// Interrupted steps, killed processes, full disks, read-only files and files that
// are not what they claim: the database is left as it was, byte for byte.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include "benchlog/migrate.hpp"
#include "db_util.hpp"

namespace benchlog::test {
namespace {

namespace m = benchlog::migrate;

struct injected_fault : std::runtime_error {
   injected_fault() : std::runtime_error( "injected fault" ) {}
};

std::vector< int > steps_applied_to( const std::string& fixture )
{
   memory_dir dir;
   const auto path = make_fixture( dir, fixture );
   std::vector< int > out;
   for( const auto& s : m::check_file( path.string() ).steps ) {
      out.push_back( s.number );
   }
   return out;
}

TEST( migrate_faults, a_step_that_fails_before_commit_leaves_the_database_as_before_that_step )
{
   for( const auto& fixture : fixture_names() ) {
      for( const int failing : steps_applied_to( fixture ) ) {
         SCOPED_TRACE( fixture + " step " + std::to_string( failing ) );
         memory_dir dir;
         const auto path = make_fixture( dir, fixture );
         std::string before_step;
         m::options o;
         o.before_step = [ & ]( int step ) {
            if( step == failing ) {
               before_step = read_bytes( path );
            }
         };
         o.before_commit = [ & ]( int step, sqlite3* ) {
            if( step == failing ) {
               throw injected_fault();   // after all the step's statements and its record
            }
         };
         EXPECT_THROW( m::migrate_file( path.string(), o ), injected_fault );
         ASSERT_FALSE( before_step.empty() );
         EXPECT_EQ( read_bytes( path ), before_step );
         EXPECT_FALSE( fs::exists( path.string() + "-journal" ) );

         // The next migrate finishes the job, with the same result as one without a fault.
         m::migrate_file( path.string() );
         memory_dir other;
         const auto reference = make_fixture( other, fixture );
         m::migrate_file( reference.string() );
         db a( path, true );
         db b( reference, true );
         EXPECT_EQ( a.dump(), b.dump() );
      }
   }
}

TEST( migrate_faults, an_error_thrown_by_sqlite_inside_a_step_rolls_it_back )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "moveit-script-2" );
   const std::string original = read_bytes( path );
   m::options o;
   o.before_commit = []( int step, sqlite3* d ) {
      if( step == 2 ) {
         // A statement that fails inside the transaction, as a full disk or a constraint would.
         sqlite3_exec( d, "INSERT INTO no_such_table VALUES (1)", nullptr, nullptr, nullptr );
         throw m::error( m::error::reason::io, "no such table" );
      }
   };
   try {
      m::migrate_file( path.string(), o );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::io );
      EXPECT_NE( std::string( e.what() ).find( "step 2 (experiment-columns) failed and was rolled back" ), std::string::npos ) << e.what();
   }
   EXPECT_EQ( read_bytes( path ), original );
}

TEST( migrate_faults, a_process_killed_inside_a_step_leaves_the_step_undone )
{
   for( const int killed_at : { 1, 2 } ) {
      SCOPED_TRACE( killed_at );
      memory_dir dir;
      const auto path = make_fixture( dir, "ompl-0.14" );
      const auto snapshot = dir / "snapshot";
      const pid_t child = ::fork();
      ASSERT_GE( child, 0 );
      if( child == 0 ) {
         m::options o;
         o.before_step = [ & ]( int step ) {
            if( step == killed_at ) {
               write_bytes( snapshot, read_bytes( path ) );
            }
         };
         o.before_commit = [ & ]( int step, sqlite3* ) {
            if( step == killed_at ) {
               ::kill( ::getpid(), SIGKILL );   // no rollback, no cleanup: a crash
            }
         };
         try {
            m::migrate_file( path.string(), o );
         }
         catch( ... ) {
         }
         ::_exit( 0 );
      }
      int status = 0;
      ::waitpid( child, &status, 0 );
      ASSERT_TRUE( WIFSIGNALED( status ) );
      // The hot journal is there; the next connection rolls it back.
      EXPECT_TRUE( fs::exists( path.string() + "-journal" ) );
      {
         db d( path );
         EXPECT_EQ( d.one( "PRAGMA integrity_check" ), "t:ok" );
      }
      EXPECT_EQ( read_bytes( path ), read_bytes( snapshot ) );
      const m::report r = m::migrate_file( path.string() );
      EXPECT_EQ( r.steps.front().number, killed_at );
      expect_planner_arena_reads( path );
   }
}

TEST( migrate_faults, a_full_database_is_an_io_error_and_changes_nothing )
{
   for( const auto& fixture : fixture_names() ) {
      SCOPED_TRACE( fixture );
      memory_dir dir;
      const auto path = make_fixture( dir, fixture );
      const std::string original = read_bytes( path );
      m::options o;
      // SQLite's own way to make the disk full: no page beyond the current ones.
      o.on_open = []( sqlite3* d ) {
         sqlite3_exec( d, "PRAGMA max_page_count = 1", nullptr, nullptr, nullptr );
      };
      try {
         m::migrate_file( path.string(), o );
         FAIL() << "no error";
      }
      catch( const m::error& e ) {
         EXPECT_EQ( e.error_reason(), m::error::reason::io );
         EXPECT_NE( std::string( e.what() ).find( "full" ), std::string::npos ) << e.what();
         EXPECT_EQ( e.error_kind(), benchlog::error::kind::io );
      }
      EXPECT_EQ( read_bytes( path ), original );
   }
}

// A real file system that is full or read-only (needs root to mount; skipped otherwise).
class tmpfs {
public:
   explicit tmpfs( const fs::path& dir, const std::string& size ) : m_dir( dir )
   {
      fs::create_directories( dir );
      m_mounted = ::geteuid() == 0 && ::mount( "tmpfs", dir.c_str(), "tmpfs", 0, ( "size=" + size ).c_str() ) == 0;
   }
   ~tmpfs()
   {
      if( m_mounted ) {
         ::umount2( m_dir.c_str(), MNT_DETACH );
      }
   }
   tmpfs( const tmpfs& ) = delete;
   tmpfs& operator=( const tmpfs& ) = delete;
   bool mounted() const noexcept { return m_mounted; }
   bool remount_read_only()
   {
      return ::mount( "tmpfs", m_dir.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr ) == 0;
   }

private:
   fs::path m_dir;
   bool m_mounted = false;
};

TEST( migrate_faults, a_full_disk_is_an_io_error_and_changes_nothing )
{
   memory_dir dir;
   const tmpfs small( dir / "mnt", "256k" );
   if( !small.mounted() ) {
      GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
   }
   const auto path = dir / "mnt" / "moveit-script-2.db";
   {
      memory_dir build;
      fs::copy_file( make_fixture( build, "moveit-script-2" ), path );
   }
   // Fill the rest of the file system.
   {
      std::ofstream filler( dir / "mnt" / "filler", std::ios::binary );
      const std::string block( 4096, 'x' );
      while( filler.write( block.data(), std::streamsize( block.size() ) ) && filler.flush() ) {
      }
   }
   const std::string original = read_bytes( path );
   try {
      m::migrate_file( path.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::io ) << e.what();
   }
   EXPECT_EQ( read_bytes( path ), original );
   fs::remove( dir / "mnt" / "filler" );
   // With room again, it migrates.
   EXPECT_TRUE( m::migrate_file( path.string() ).changed() );
}

TEST( migrate_faults, a_read_only_file_system_is_an_io_error )
{
   memory_dir dir;
   tmpfs mounted( dir / "mnt", "1m" );
   if( !mounted.mounted() ) {
      GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
   }
   const auto path = dir / "mnt" / "ompl-1.x.db";
   {
      memory_dir build;
      fs::copy_file( make_fixture( build, "ompl-1.x" ), path );
   }
   ASSERT_TRUE( mounted.remount_read_only() );
   const std::string original = read_bytes( path );
   try {
      m::migrate_file( path.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::io );
      EXPECT_NE( std::string( e.what() ).find( "read-only" ), std::string::npos ) << e.what();
   }
   EXPECT_EQ( read_bytes( path ), original );
   // Reading still works: --check and info.
   EXPECT_TRUE( m::check_file( path.string() ).changed() );
}

TEST( migrate_faults, a_read_only_file_is_refused_even_for_root )
{
   memory_dir dir;
   const auto path = make_fixture( dir, "ompl-1.x" );
   fs::permissions( path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read );
   const std::string original = read_bytes( path );
   try {
      m::migrate_file( path.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::io );
      EXPECT_NE( std::string( e.what() ).find( "read-only" ), std::string::npos ) << e.what();
   }
   EXPECT_EQ( read_bytes( path ), original );
   EXPECT_TRUE( m::check_file( path.string() ).changed() );
   // A read-only database that needs nothing is fine.
   fs::permissions( path, fs::perms::owner_write, fs::perm_options::add );
   m::migrate_file( path.string() );
   fs::permissions( path, fs::perms::owner_write, fs::perm_options::remove );
   EXPECT_FALSE( m::migrate_file( path.string() ).changed() );
}

TEST( migrate_faults, a_file_that_is_not_sqlite )
{
   memory_dir dir;
   const auto path = dir / "log.db";
   write_bytes( path, "OMPL version 1.5.2\nExperiment x\n" );
   try {
      m::migrate_file( path.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::not_a_database );
      EXPECT_NE( std::string( e.what() ).find( "not an SQLite database" ), std::string::npos ) << e.what();
      EXPECT_EQ( e.error_kind(), benchlog::error::kind::invalid );
   }
   EXPECT_EQ( read_bytes( path ), "OMPL version 1.5.2\nExperiment x\n" );
   EXPECT_FALSE( m::is_sqlite_file( path.string() ) );
}

TEST( migrate_faults, a_damaged_database )
{
   memory_dir dir;
   const auto good = make_fixture( dir, "moveit-script-2" );
   const std::string bytes = read_bytes( good );
   ASSERT_GT( bytes.size(), 8192u );
   // Header only: SQLite's magic, then nothing.
   const auto truncated = dir / "truncated.db";
   write_bytes( truncated, bytes.substr( 0, 100 ) );
   EXPECT_THROW( m::migrate_file( truncated.string() ), m::error );
   EXPECT_EQ( read_bytes( truncated ), bytes.substr( 0, 100 ) );
   // A page overwritten with garbage.
   const auto damaged = dir / "damaged.db";
   std::string broken = bytes;
   for( std::size_t i = 4096 + 8; i < 8192; ++i ) {
      broken[ i ] = char( i * 7 );
   }
   write_bytes( damaged, broken );
   try {
      m::migrate_file( damaged.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::io ) << e.what();
   }
   EXPECT_EQ( read_bytes( damaged ), broken );
}

TEST( migrate_faults, unknown_and_newer_layouts_are_refused )
{
   memory_dir dir;
   const auto unknown = dir / "unknown.db";
   {
      db d( unknown );
      d.exec( "CREATE TABLE results (planner TEXT, time REAL); INSERT INTO results VALUES ('RRT', 0.5)" );
   }
   const std::string original = read_bytes( unknown );
   try {
      m::migrate_file( unknown.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::unknown_layout );
      EXPECT_NE( std::string( e.what() ).find( "no table experiments" ), std::string::npos ) << e.what();
      EXPECT_EQ( e.error_kind(), benchlog::error::kind::invalid );
   }
   EXPECT_THROW( m::check_file( unknown.string() ), m::error );
   EXPECT_EQ( read_bytes( unknown ), original );

   const auto newer = make_fixture( dir, "ompl-1.x" );
   {
      db d( newer );
      d.exec( "PRAGMA user_version = 99" );
   }
   const std::string newer_bytes = read_bytes( newer );
   try {
      m::migrate_file( newer.string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::newer_layout );
   }
   EXPECT_EQ( read_bytes( newer ), newer_bytes );
}

TEST( migrate_faults, a_missing_file_is_an_io_error_and_is_not_created )
{
   memory_dir dir;
   try {
      m::migrate_file( ( dir / "missing.db" ).string() );
      FAIL() << "no error";
   }
   catch( const m::error& e ) {
      EXPECT_EQ( e.error_reason(), m::error::reason::io );
   }
   EXPECT_FALSE( fs::exists( dir / "missing.db" ) );
}

}  // namespace
}  // namespace benchlog::test
