// benchlog merge against Debian's ompl_benchmark_statistics: the same logs give
// the same database, table by table, column by column and value by value (with
// its storage class), except where a deliberate fix of spec/database.md says otherwise.
#include <gtest/gtest.h>

#include "support.hpp"

namespace benchlog::test {

namespace {

std::vector< fs::path > candidate_logs()
{
   std::vector< fs::path > logs = files_in( fixtures_dir() / "valid", ".log" );
   for( const char* dir : { "dialects", "public" } ) {
      for( auto& p : files_in( shared_dir() / "corpus" / dir, ".log" ) ) {
         logs.push_back( std::move( p ) );
      }
   }
   return logs;
}

std::string test_name( const fs::path& p )
{
   std::string s = p.parent_path().filename().string() + "_" + p.stem().string();
   for( char& c : s ) {
      if( !std::isalnum( static_cast< unsigned char >( c ) ) ) {
         c = '_';
      }
   }
   return s;
}

enum class readable { default_mode, moveit_mode, no };

// How the reference reads the log; `db` holds its database when it does.
readable reference_reads( const fs::path& db, const fs::path& log )
{
   if( reference( db, { log } ).status == 0 ) {
      return readable::default_mode;
   }
   fs::remove( db );
   if( reference( db, { log }, true ).status == 0 ) {
      return readable::moveit_mode;
   }
   fs::remove( db );
   return readable::no;
}

class one_log : public ::testing::TestWithParam< fs::path > {};

TEST_P( one_log, same_database_as_the_reference )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
   }
   const fs::path& log = GetParam();
   temp_dir dir;
   const readable how = reference_reads( dir / "ref.db", log );
   const process_result ours = merge( { "-q", "-d", ( dir / "ours.db" ).string(), log.string() } );
   if( how == readable::no ) {
      // The reference cannot read it: benchlog merges it, unless the log is invalid.
      if( ours.status != 0 ) {
         const process_result check = run( { benchlog_exe().string(), "validate", "-q", log.string() } );
         EXPECT_EQ( check.status, 1 ) << "rejected a valid log the reference cannot read:\n" << ours.err;
         EXPECT_EQ( ours.status, 1 ) << ours.err;
      }
      else {
         EXPECT_EQ( database( dir / "ours.db" ).scalar( "SELECT count(*) FROM experiments" ), 1 );
      }
      return;
   }
   ASSERT_EQ( ours.status, 0 ) << ours.err;
   const comparison c = compare( dir / "ours.db", dir / "ref.db" );
   EXPECT_TRUE( c.unexplained.empty() ) << log << ( how == readable::moveit_mode ? " (reference with --moveit)" : "" ) << ":\n" << describe( c );
}

INSTANTIATE_TEST_SUITE_P( logs, one_log, ::testing::ValuesIn( candidate_logs() ), []( const ::testing::TestParamInfo< fs::path >& p ) { return test_name( p.param ); } );

// The valid logs (benchlog validate) the reference reads in one mode. It says
// "Processing FILE" before each log, so the last one named when it fails is the one
// it cannot read; the probe goes on after it with the rest.
std::vector< fs::path > readable_logs( readable mode, const std::vector< fs::path >& from )
{
   temp_dir scratch;
   std::vector< fs::path > remaining;
   for( const auto& l : from ) {
      if( ( mode == readable::moveit_mode || !reference_would_hang( l ) ) && run( { benchlog_exe().string(), "validate", "-q", l.string() } ).status == 0 ) {
         remaining.push_back( l );
      }
   }
   std::vector< fs::path > readable;
   while( !remaining.empty() ) {
      fs::remove( scratch / "probe.db" );
      const process_result r = reference( scratch / "probe.db", remaining, mode == readable::moveit_mode );
      if( r.status == 0 ) {
         readable.insert( readable.end(), remaining.begin(), remaining.end() );
         break;
      }
      const std::size_t at = r.out.rfind( "Processing " );
      const std::string failed = at == std::string::npos ? std::string() : r.out.substr( at + 11, r.out.find( '\n', at ) - at - 11 );
      const auto it = std::find_if( remaining.begin(), remaining.end(), [ & ]( const fs::path& p ) { return p.string() == failed; } );
      if( it == remaining.end() ) {
         break;
      }
      readable.insert( readable.end(), remaining.begin(), it );
      remaining.erase( remaining.begin(), it + 1 );
   }
   return readable;
}

void many_logs( readable mode, const std::vector< fs::path >& from )
{
   const std::vector< fs::path > logs = readable_logs( mode, from );
   ASSERT_GE( logs.size(), 2u );
   temp_dir dir;
   ASSERT_EQ( reference( dir / "ref.db", logs, mode == readable::moveit_mode ).status, 0 );
   std::vector< std::string > args = { "-q", "-d", ( dir / "ours.db" ).string() };
   for( const auto& l : logs ) {
      args.push_back( l.string() );
   }
   const process_result ours = merge( args );
   ASSERT_EQ( ours.status, 0 ) << ours.err;
   const comparison c = compare( dir / "ours.db", dir / "ref.db" );
   EXPECT_TRUE( c.unexplained.empty() ) << logs.size() << " logs in one call:\n" << describe( c );
}

TEST( many_logs, fixtures_in_one_call )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
   }
   many_logs( readable::default_mode, files_in( fixtures_dir() / "valid", ".log" ) );
}

TEST( many_logs, corpus_in_one_call )
{
   if( !have_reference() || !have_shared_corpus() ) {
      GTEST_SKIP() << "needs ompl_benchmark_statistics and ../shared/corpus";
   }
   std::vector< fs::path > logs = files_in( shared_dir() / "corpus" / "public", ".log" );
   for( auto& p : files_in( shared_dir() / "corpus" / "dialects", ".log" ) ) {
      logs.push_back( std::move( p ) );
   }
   many_logs( readable::default_mode, logs );
}

TEST( many_logs, moveit_legacy_logs_in_one_call )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
   }
   std::vector< fs::path > logs;
   for( const auto& l : candidate_logs() ) {
      if( read_file( l ).find( "\nGoal name" ) != std::string::npos ) {
         logs.push_back( l );
      }
   }
   if( logs.size() < 2 ) {
      GTEST_SKIP() << "fewer than two legacy MoveIt logs";
   }
   many_logs( readable::moveit_mode, logs );
}

// Parsing in parallel changes nothing: ids follow the order of the command line.
TEST( many_logs, parallel_parsing_gives_the_same_database )
{
   const std::vector< fs::path > logs = candidate_logs();
   temp_dir dir;
   std::vector< std::string > one = { "-q", "-j", "1", "-d", ( dir / "one.db" ).string() };
   std::vector< std::string > two = { "-q", "-j", "2", "-d", ( dir / "two.db" ).string() };
   for( const auto& l : logs ) {
      one.push_back( l.string() );
      two.push_back( l.string() );
   }
   const process_result a = merge( one );
   const process_result b = merge( two );
   EXPECT_EQ( a.status, b.status );
   const comparison c = compare( dir / "two.db", dir / "one.db" );
   EXPECT_TRUE( c.unexplained.empty() && c.fixes.empty() ) << describe( c );
   const std::string hashes = "SELECT hash, experimentid FROM benchlog_logs ORDER BY experimentid";
   EXPECT_TRUE( database( dir / "one.db" ).query( hashes ) == database( dir / "two.db" ).query( hashes ) );
}

// Merging into a database the reference built continues its ids and shares its planners.
TEST( many_logs, appending_to_a_reference_database )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
   }
   const fs::path first = fixtures_dir() / "valid" / "ompl-1.6-two-planners.log";
   const fs::path second = fixtures_dir() / "valid" / "ompl-1.6-enum10.log";
   const fs::path third = fixtures_dir() / "valid" / "ompl-2.0.log";
   temp_dir dir;
   ASSERT_EQ( reference( dir / "ref.db", { first } ).status, 0 );
   fs::copy_file( dir / "ref.db", dir / "ours.db" );
   ASSERT_EQ( reference( dir / "ref.db", { second, third }, false, true ).status, 0 );
   const process_result ours = merge( { "-q", "-d", ( dir / "ours.db" ).string(), second.string(), third.string() } );
   ASSERT_EQ( ours.status, 0 ) << ours.err;
   const comparison c = compare( dir / "ours.db", dir / "ref.db" );
   EXPECT_TRUE( c.unexplained.empty() ) << describe( c );
   EXPECT_EQ( database( dir / "ours.db" ).scalar( "PRAGMA user_version" ), 1 );
}

// Column names that ompl_benchmark_statistics writes bare are quoted by benchlog:
// the same MySQL columns, in backquotes.
std::string unquote_columns( std::string dump )
{
   std::string out;
   for( char c : dump ) {
      if( c != '`' ) {
         out += c;
      }
   }
   return out;
}

TEST( mysql, same_dump_as_the_reference )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
   }
   temp_dir dir;
   const fs::path log = fixtures_dir() / "valid" / "ompl-1.6-two-planners.log";
   const fs::path progress = fixtures_dir() / "valid" / "ompl-0.14-progress.log";
   ASSERT_EQ( reference( dir / "ref.db", { log, progress }, false, false, true ).status, 0 );
   const process_result ours = merge( { "-q", "-d", ( dir / "ours.db" ).string(), "--mysql", ( dir / "ours.sql" ).string(), log.string(), progress.string() } );
   ASSERT_EQ( ours.status, 0 ) << ours.err;
   const std::string expected = read_file( dir / "ref.mysql" );
   const std::string got = read_file( dir / "ours.sql" );
   ASSERT_FALSE( expected.empty() );
   EXPECT_NE( got.find( "DROP TABLE IF EXISTS `experiments`;" ), std::string::npos );
   EXPECT_EQ( got.find( "benchlog_logs" ), std::string::npos );
   EXPECT_EQ( unquote_columns( got ), unquote_columns( expected ) );
}

// The views are the reference's, by default after every merge (as the reference does).
TEST( views, created_as_the_reference_creates_them )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
   }
   temp_dir dir;
   const fs::path control = fixtures_dir() / "valid" / "ompl-1.0.log";
   const fs::path legacy = fixtures_dir() / "valid" / "moveit-legacy-l1.log";
   ASSERT_EQ( reference( dir / "ref.db", { control } ).status, 0 );
   ASSERT_EQ( reference( dir / "legacy.db", { legacy }, true ).status, 0 );
   ASSERT_EQ( merge( { "-q", "-d", ( dir / "ours.db" ).string(), control.string() } ).status, 0 );
   ASSERT_EQ( merge( { "-q", "-d", ( dir / "ours-legacy.db" ).string(), legacy.string() } ).status, 0 );
   const auto views = "SELECT name, sql FROM sqlite_master WHERE type = 'view' ORDER BY name";
   EXPECT_EQ( database( dir / "ours.db" ).query( views ).size(), 2u );
   EXPECT_TRUE( database( dir / "ours.db" ).query( views ) == database( dir / "ref.db" ).query( views ) );
   // The legacy MoveIt form (total_time) without being told --moveit.
   EXPECT_TRUE( database( dir / "ours-legacy.db" ).query( views ) == database( dir / "legacy.db" ).query( views ) );
   // --views alone recreates them.
   ASSERT_EQ( database( dir / "ours.db" ).ok(), true );
   {
      sqlite3* db = nullptr;
      sqlite3_open( ( dir / "ours.db" ).c_str(), &db );
      sqlite3_exec( db, "DROP VIEW bestPlannerConfigs", nullptr, nullptr, nullptr );
      sqlite3_close( db );
   }
   ASSERT_EQ( merge( { "-q", "--views", "-d", ( dir / "ours.db" ).string() } ).status, 0 );
   EXPECT_TRUE( database( dir / "ours.db" ).query( views ) == database( dir / "ref.db" ).query( views ) );
}

}  // namespace

}  // namespace benchlog::test
