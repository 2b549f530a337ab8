// benchlog merge/export/info/migrate against a real PostgreSQL server (a throwaway
// cluster, tests/database/postgres/cluster.sh): the same database as the SQLite path,
// concurrent writers, a killed writer, a restarted server, a refused connection.
#include <chrono>
#include <iterator>
#include <set>
#include <thread>

#include "benchlog/postgres.hpp"
#include "benchlog/reference_schema.hpp"
#include "pg_support.hpp"
#include "spool.hpp"
#include "test_env.hpp"

namespace {

using namespace benchlog::test;
using namespace benchlog::test::pg;
using benchlog::test::pg::run;     // benchlog ARGS..., not any program (process.hpp)
using benchlog::test::pg::spawn;

std::vector< std::string > with( std::vector< std::string > head, const std::vector< std::string >& tail )
{
   head.insert( head.end(), tail.begin(), tail.end() );
   return head;
}

// Merging the fixtures into PostgreSQL and exporting gives the SQLite merge's
// database: ids, columns in order with their declared types, values with their
// storage classes, enums, views, sqlite_sequence. A second merge adds nothing.
TEST( Postgres, ExportEqualsSqliteMergeOnFixtures )
{
   BENCHLOG_NEED_POSTGRES();
   const auto logs = fixture_logs();
   const temp_dir dir( "benchlog-pgtest-fixtures" );
   const std::string uri = cluster::shared().create_database( "fixtures" );

   const auto s = run( with( { "merge", "-q", "-d", ( dir / "sqlite.db" ).string() }, logs ) );
   ASSERT_EQ( s.status, 0 ) << s.err;
   const auto p = run( with( { "merge", "-q", "-d", uri }, logs ) );
   ASSERT_EQ( p.status, 0 ) << p.err;
   const auto e = run( { "export", uri, "--to", "sqlite", "-o", ( dir / "export.db" ).string() } );
   ASSERT_EQ( e.status, 0 ) << e.err;
   expect_same_database( dir / "sqlite.db", dir / "export.db" );

   const auto again = run( with( { "merge", "-d", uri }, logs ) );
   EXPECT_EQ( again.status, 0 ) << again.err;
   EXPECT_NE( again.out.find( "0 logs merged (0 runs), " + std::to_string( logs.size() ) + " skipped" ), std::string::npos ) << again.out;
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM benchlog_logs" ), std::int64_t( logs.size() ) );
   const auto e2 = run( { "export", uri, "--to", "sqlite", "-o", ( dir / "export2.db" ).string() } );
   ASSERT_EQ( e2.status, 0 ) << e2.err;
   expect_same_database( dir / "sqlite.db", dir / "export2.db" );
}

// One log at a time, each in its own process: the same as one call (16 logs).
TEST( Postgres, OneLogAtATimeEqualsOneCall )
{
   BENCHLOG_NEED_POSTGRES();
   auto logs = fixture_logs();
   logs.resize( std::min< std::size_t >( logs.size(), 16 ) );   // a process each: keep it short
   const temp_dir dir( "benchlog-pgtest-one-at-a-time" );
   const std::string uri = cluster::shared().create_database( "one_at_a_time" );
   ASSERT_EQ( run( with( { "merge", "-q", "-d", ( dir / "sqlite.db" ).string() }, logs ) ).status, 0 );
   for( const auto& log : logs ) {
      const auto p = run( { "merge", "-q", "-d", uri, log } );
      ASSERT_EQ( p.status, 0 ) << log << ": " << p.err;
   }
   ASSERT_EQ( run( { "export", uri, "--to", "sqlite", "-o", ( dir / "export.db" ).string() } ).status, 0 );
   expect_same_database( dir / "sqlite.db", dir / "export.db" );
}

// Hostile and awkward names (quotes, SQL, 64+ bytes, other spellings of a column
// another log created), values beyond double's range, a rejected log.
TEST( Postgres, HostileNamesAndValues )
{
   BENCHLOG_NEED_POSTGRES();
   const temp_dir dir( "benchlog-pgtest-hostile" );
   const std::string header = "OMPL version 1.6.0\nExperiment hostile NAME\n3 experiment properties\n"
                              "x CHECK(0) INTEGER = 5\ntime REAL); DROP TABLE experiments; -- REAL = 1.5\n"
                              "an experiment property whose name is far longer than sixty-three bytes of PostgreSQL STRING = it's\n"
                              "Running on host\nStarting at 2024-01-01 00:00:00\n<<<|\nsetup\n|>>>\n<<<|\ncpu\n|>>>\n1 is the random seed\n"
                              "5 seconds per run\n4096 MB per run\n2 runs per planner\n1.0 seconds spent to collect the data\n0 enum types\n1 planners\n"
                              "geometric_RRT\n1 common properties\nrange = 0\n5 properties for each run\n"
                              "time REAL) DROP TABLE experiments -- REAL\nSAY \"hi\" INTEGER\n"
                              "a run property whose name is far longer than sixty-three bytes of PostgreSQL REAL\nSOLVED BOOLEAN\nTIME REAL\n2 runs\n"
                              "1e999; 3; 1e-400; true; 0.25; \n-1e999; -4; 2.5e-310; false; 0.5; \n.\n";
   std::string one = header;
   one.replace( one.find( "NAME" ), 4, "one" );
   std::string two = header;
   two.replace( two.find( "NAME" ), 4, "two" );
   for( const char* from : { "SAY \"hi\"", "SOLVED", "TIME REAL" } ) {
      std::string to = from;
      std::transform( to.begin(), to.end(), to.begin(), []( char c ) { return char( std::tolower( static_cast< unsigned char >( c ) ) ); } );
      two.replace( two.find( from ), std::string( from ).size(), to );
   }
   std::ofstream( dir / "one.log" ) << one;
   std::ofstream( dir / "two.log" ) << two;
   std::ofstream( dir / "truncated.log" ) << header.substr( 0, header.size() / 2 );
   const std::vector< std::string > logs = { ( dir / "one.log" ).string(), ( dir / "truncated.log" ).string(), ( dir / "two.log" ).string() };

   const std::string uri = cluster::shared().create_database( "hostile" );
   const auto s = run( with( { "merge", "-q", "-d", ( dir / "sqlite.db" ).string() }, logs ) );
   ASSERT_EQ( s.status, 1 ) << s.err;   // the truncated log is rejected
   const auto p = run( with( { "merge", "-q", "-d", uri }, logs ) );
   ASSERT_EQ( p.status, 1 ) << p.err;
   EXPECT_NE( p.err.find( "truncated.log: error: log rejected" ), std::string::npos ) << p.err;
   ASSERT_EQ( run( { "export", uri, "--to", "sqlite", "-o", ( dir / "export.db" ).string() } ).status, 0 );
   expect_same_database( dir / "sqlite.db", dir / "export.db" );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM experiments" ), 2 );
}

// Eight processes merge overlapping sets of the logs at once: every log is there
// exactly once, planner configurations are not duplicated, and the export is, as a
// set of experiments, planners and runs, the database one SQLite merge of the logs
// builds in the order the writers committed them. The order matters and is not
// known in advance: the first log with a column gives it its spelling and declared
// type, and so the storage class of later values (ompl-1.1-untyped-expprops.log
// declares num_obstacles without a type, the others INTEGER). The test cluster
// records commit timestamps (cluster.sh), which give that order.
TEST( Postgres, EightConcurrentWritersOverlapping )
{
   BENCHLOG_NEED_POSTGRES();
   const auto logs = fixture_logs();
   const temp_dir dir( "benchlog-pgtest-concurrent" );
   const std::string uri = cluster::shared().create_database( "concurrent" );

   std::set< std::string > covered;
   std::vector< pid_t > writers;
   for( std::size_t w = 0; w < 8; ++w ) {
      std::vector< std::string > mine;
      for( std::size_t i = 0; i < logs.size(); ++i ) {
         if( ( i + w ) % 3 != 0 ) {   // each log in five or six of the eight sets
            mine.push_back( logs[ i ] );
         }
      }
      std::rotate( mine.begin(), mine.begin() + std::ptrdiff_t( ( w * 7 ) % mine.size() ), mine.end() );
      if( w % 2 == 1 ) {
         std::reverse( mine.begin(), mine.end() );
      }
      covered.insert( mine.begin(), mine.end() );
      writers.push_back( spawn( with( { "merge", "-q", "-j", "1", "-d", uri }, mine ), dir / ( "out" + std::to_string( w ) ), dir / ( "err" + std::to_string( w ) ) ) );
   }
   ASSERT_EQ( covered.size(), logs.size() );
   for( std::size_t w = 0; w < writers.size(); ++w ) {
      EXPECT_EQ( wait_for( writers[ w ] ), 0 ) << read_file( dir / ( "err" + std::to_string( w ) ) );
   }
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM benchlog_logs" ), std::int64_t( logs.size() ) );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM experiments" ), std::int64_t( logs.size() ) );
   EXPECT_EQ( scalar( uri, "SELECT count(*) - count(DISTINCT (name, settings)) FROM \"plannerConfigs\"" ), 0 );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM \"plannerConfigs\" p WHERE NOT EXISTS (SELECT 1 FROM benchlog_planner_uses u WHERE u.plannerid = p.id)" ), 0 );

   const auto order = column( uri, "SELECT file FROM benchlog_logs ORDER BY pg_xact_commit_timestamp(xmin), hash" );
   ASSERT_EQ( std::set< std::string >( order.begin(), order.end() ), covered );
   ASSERT_EQ( run( with( { "merge", "-q", "-d", ( dir / "sqlite.db" ).string() }, order ) ).status, 0 );
   ASSERT_EQ( run( { "export", uri, "--to", "sqlite", "-o", ( dir / "export.db" ).string() } ).status, 0 );
   const auto expected = runs_as_set( dir / "sqlite.db" );
   const auto actual = runs_as_set( dir / "export.db" );
   ASSERT_EQ( expected.size(), actual.size() );
   std::vector< std::string > missing;
   std::vector< std::string > extra;
   std::set_difference( expected.begin(), expected.end(), actual.begin(), actual.end(), std::back_inserter( missing ) );
   std::set_difference( actual.begin(), actual.end(), expected.begin(), expected.end(), std::back_inserter( extra ) );
   EXPECT_TRUE( missing.empty() && extra.empty() ) << missing.size() << " runs differ; the first expected one:\n"
                                                   << ( missing.empty() ? "" : missing.front() ) << "\nthe first exported one:\n"
                                                   << ( extra.empty() ? "" : extra.front() );
   sqlite_file a( dir / "sqlite.db" );
   sqlite_file b( dir / "export.db" );
   for( const std::string table : { "experiments", "runs", "progress" } ) {
      // Names and declared types; the order of the columns follows the commits too.
      const auto info = "SELECT name, type FROM pragma_table_info('" + table + "') ORDER BY cid";
      EXPECT_EQ( a.rows( info ), b.rows( info ) ) << table;
   }
   EXPECT_EQ( a.rows( "SELECT name, settings FROM plannerConfigs ORDER BY 1, 2" ), b.rows( "SELECT name, settings FROM plannerConfigs ORDER BY 1, 2" ) );
   EXPECT_EQ( a.rows( "SELECT name, value, description FROM enums ORDER BY 1, 2" ), b.rows( "SELECT name, value, description FROM enums ORDER BY 1, 2" ) );
}

// A writer killed with SIGKILL while it sends a large log: that log is absent
// (nothing of it, not even its new columns), the other writer completes, and the
// log merges afterwards.
TEST( Postgres, KilledWriterLeavesNothing )
{
   BENCHLOG_NEED_POSTGRES();
   const temp_dir dir( "benchlog-pgtest-killed" );
   const std::string uri = cluster::shared().create_database( "killed" );
   write_big_log( dir / "big.log", "victim", 60000 );
   const auto others = fixture_logs();

   const pid_t victim = spawn( { "merge", "-q", "-d", uri, ( dir / "big.log" ).string() }, dir / "victim.out", dir / "victim.err" );
   ASSERT_GT( victim, 0 ) << "cannot start benchlog";   // never kill( -1 )
   const pid_t survivor = spawn( with( { "merge", "-q", "-j", "1", "-d", uri }, others ), dir / "survivor.out", dir / "survivor.err" );
   // Kill it while its COPY runs if that can be seen, otherwise after a while.
   bool seen = false;
   const auto start = std::chrono::steady_clock::now();
   while( std::chrono::steady_clock::now() - start < std::chrono::seconds( 20 ) ) {
      if( scalar( uri, "SELECT count(*) FROM pg_stat_activity WHERE query LIKE 'COPY \"runs\"%' AND state = 'active'" ) > 0 ) {
         seen = true;
         break;
      }
      int status = 0;
      if( ::waitpid( victim, &status, WNOHANG ) == victim ) {
         FAIL() << "the writer finished before it could be killed: " << read_file( dir / "victim.err" );
      }
      std::this_thread::sleep_for( std::chrono::milliseconds( 5 ) );
   }
   ::kill( victim, SIGKILL );
   EXPECT_EQ( wait_for( victim ), 128 + SIGKILL );
   EXPECT_EQ( wait_for( survivor ), 0 ) << read_file( dir / "survivor.err" );
   std::cout << "killed " << ( seen ? "during its COPY" : "before its COPY showed" ) << '\n';

   // The server notices the dead client; wait until its backend has gone.
   for( int i = 0; i < 200 && scalar( uri, "SELECT count(*) FROM pg_stat_activity WHERE query LIKE 'COPY%' AND pid <> pg_backend_pid()" ) > 0; ++i ) {
      std::this_thread::sleep_for( std::chrono::milliseconds( 50 ) );
   }
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM experiments WHERE name = 'victim'" ), 0 );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM benchlog_logs" ), std::int64_t( others.size() ) );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM experiments" ), std::int64_t( others.size() ) );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM runs r WHERE NOT EXISTS (SELECT 1 FROM experiments e WHERE e.id = r.experimentid)" ), 0 );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM pg_attribute WHERE attrelid = 'runs'::regclass AND attname = 'states'" ), 0 );

   const auto again = run( { "merge", "-q", "-d", uri, ( dir / "big.log" ).string() } );
   EXPECT_EQ( again.status, 0 ) << again.err;
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM runs r JOIN experiments e ON e.id = r.experimentid WHERE e.name = 'victim'" ), 60000 );
}

// A writer's memory does not grow with the log: the COPY text of a log in flight
// goes to a temporary file beyond a few MiB (database/postgres/src/spool.hpp).
// Measured: 10,000 and 160,000 runs (1.6 million progress rows, 26 MB), peak
// resident memory 19 and 46 MB; 24 and 137 MB when the text was held in memory.
TEST( Postgres, WriterMemoryFlatInLogSize )
{
   BENCHLOG_NEED_POSTGRES();
   if( under_address_sanitizer ) {
      // ASan keeps freed memory in a quarantine (256 MiB by default) instead of reusing
      // it, so the writer's peak grows with all it ever allocated: nothing to measure.
      GTEST_SKIP() << "peak memory is not meaningful under AddressSanitizer";
   }
   const temp_dir dir( "benchlog-pgtest-memory" );
   long peak[ 2 ] = { 0, 0 };
   const std::size_t runs[ 2 ] = { 10000, 160000 };
   for( int k = 0; k < 2; ++k ) {
      const std::string name = "memory" + std::to_string( runs[ k ] );
      const fs::path log = dir / ( name + ".log" );
      write_progress_log( log, name, runs[ k ], 10 );
      const std::string uri = cluster::shared().create_database( name );
      const pid_t writer = spawn( { "merge", "-q", "-d", uri, log.string() }, dir / ( name + ".out" ), dir / ( name + ".err" ) );
      ASSERT_EQ( wait_for( writer, &peak[ k ] ), 0 ) << read_file( dir / ( name + ".err" ) );
      EXPECT_EQ( scalar( uri, "SELECT count(*) FROM runs" ), std::int64_t( runs[ k ] ) );
      EXPECT_EQ( scalar( uri, "SELECT count(*) FROM progress" ), std::int64_t( runs[ k ] * 10 ) );
   }
   std::cout << "peak resident memory: " << peak[ 0 ] / 1024 << " MiB for " << runs[ 0 ] << " runs, " << peak[ 1 ] / 1024 << " MiB for " << runs[ 1 ] << '\n';
   // The log is memory-mapped: its pages may count while they are read.
   EXPECT_LT( peak[ 1 ] - peak[ 0 ], 40 * 1024 );
}

// The COPY text beyond the memory bound goes to a file and is read back whole, as
// often as a retried transaction needs it.
TEST( Postgres, SpoolKeepsEveryByteBeyondItsBound )
{
   benchlog::postgres::spool s;
   std::string expected;
   for( std::size_t row = 0; expected.size() < 3 * benchlog::postgres::spool::memory_bound; ++row ) {
      const std::string line = std::to_string( row ) + "\t" + std::string( row % 97, 'x' ) + "\n";
      s.text() += line;
      s.row_done();
      expected += line;
   }
   EXPECT_LE( s.text().size(), benchlog::postgres::spool::memory_bound );
   EXPECT_EQ( s.size(), expected.size() );
   for( int replay = 0; replay < 2; ++replay ) {
      std::string got;
      EXPECT_TRUE( s.replay( [ & ]( const char* bytes, std::size_t size ) {
         EXPECT_LE( size, benchlog::postgres::spool::chunk );
         got.append( bytes, size );
         return true;
      } ) );
      EXPECT_TRUE( got == expected );
   }
   std::size_t calls = 0;
   EXPECT_FALSE( s.replay( [ & ]( const char*, std::size_t ) { return ++calls < 2; } ) );
   EXPECT_EQ( calls, 2u );

   // No temporary folder: a clear error, not a lost row.
   const char* old = std::getenv( "TMPDIR" );
   const std::string saved = old != nullptr ? old : "";
   ::setenv( "TMPDIR", "/nonexistent/benchlog", 1 );
   benchlog::postgres::spool nowhere;
   nowhere.text().assign( benchlog::postgres::spool::memory_bound, 'y' );
   try {
      nowhere.row_done();
      ADD_FAILURE() << "no error";
   }
   catch( const benchlog::postgres::error& e ) {
      EXPECT_NE( std::string( e.what() ).find( "cannot create a temporary file in /nonexistent/benchlog" ), std::string::npos ) << e.what();
   }
   if( old != nullptr ) {
      ::setenv( "TMPDIR", saved.c_str(), 1 );
   }
   else {
      ::unsetenv( "TMPDIR" );
   }
}

// The server restarts between merges (and between the logs of one merge): the
// next merge connects again, nothing is lost or doubled.
TEST( Postgres, ServerRestartedBetweenMerges )
{
   BENCHLOG_NEED_POSTGRES();
   std::string why;
   auto own = cluster::start_private( why );
   ASSERT_TRUE( own ) << why;
   const temp_dir dir( "benchlog-pgtest-restart" );
   const auto logs = fixture_logs();
   const std::vector< std::string > first( logs.begin(), logs.begin() + std::ptrdiff_t( logs.size() / 2 ) );
   const std::vector< std::string > second( logs.begin() + std::ptrdiff_t( logs.size() / 2 ), logs.end() );
   const std::string uri = own->create_database( "restart" );
   ASSERT_EQ( run( with( { "merge", "-q", "-d", uri }, first ) ).status, 0 );
   ASSERT_TRUE( own->restart() );
   ASSERT_EQ( run( with( { "merge", "-q", "-d", uri }, second ) ).status, 0 );
   ASSERT_TRUE( own->restart() );
   // PG* variables and "pg:" instead of a URI; everything is already there.
   const auto p = run( with( { "merge", "-d", "pg:" }, logs ), { "PGHOST=" + own->socket(), "PGPORT=5432", "PGUSER=" + own->user(), "PGDATABASE=restart" } );
   EXPECT_EQ( p.status, 0 ) << p.err;
   EXPECT_NE( p.out.find( std::to_string( logs.size() ) + " skipped" ), std::string::npos ) << p.out;
   ASSERT_EQ( run( with( { "merge", "-q", "-d", ( dir / "sqlite.db" ).string() }, logs ) ).status, 0 );
   ASSERT_EQ( run( { "export", uri, "--to", "sqlite", "-o", ( dir / "export.db" ).string() } ).status, 0 );
   expect_same_database( dir / "sqlite.db", dir / "export.db" );
}

// No server: a clear message and exit code 3 (spec/database.md, "PostgreSQL").
TEST( Postgres, ConnectionRefused )
{
   const std::string uri = "postgresql://127.0.0.1:1/benchlog?connect_timeout=5";
   const auto log = ( fixtures_dir() / "valid" / "ompl-1.0.log" ).string();
   const auto m = run( { "merge", "-d", uri, log } );
   EXPECT_EQ( m.status, 3 ) << m.err;
   EXPECT_NE( m.err.find( "cannot connect to postgresql://127.0.0.1:1/benchlog" ), std::string::npos ) << m.err;
   EXPECT_NE( m.err.find( "refused" ), std::string::npos ) << m.err;
   for( const std::vector< std::string >& args : { std::vector< std::string >{ "info", uri }, { "export", uri, "--to", "sqlite", "-o", "/nonexistent/x.db" }, { "migrate", uri } } ) {
      const auto r = run( args );
      EXPECT_EQ( r.status, 3 ) << args[ 0 ] << ": " << r.err;
      EXPECT_NE( r.err.find( "cannot connect" ), std::string::npos ) << r.err;
   }
   // A password never shows in a message.
   const auto secret = run( { "merge", "-d", "postgresql://me:s3cret@127.0.0.1:1/x", log } );
   EXPECT_EQ( secret.status, 3 );
   EXPECT_EQ( secret.err.find( "s3cret" ), std::string::npos ) << secret.err;
}

// migrate creates the layout (or says it is current), info describes the database,
// export --experiment keeps one experiment.
TEST( Postgres, MigrateInfoAndExperimentFilter )
{
   BENCHLOG_NEED_POSTGRES();
   const temp_dir dir( "benchlog-pgtest-migrate" );
   const std::string uri = cluster::shared().create_database( "migrate" );
   EXPECT_EQ( run( { "migrate", "--check", uri } ).status, 1 );
   const auto m = run( { "migrate", uri } );
   EXPECT_EQ( m.status, 0 ) << m.err;
   EXPECT_NE( m.out.find( "created the benchlog tables" ), std::string::npos ) << m.out;
   const auto again = run( { "migrate", uri } );
   EXPECT_EQ( again.status, 0 );
   EXPECT_NE( again.out.find( "nothing to do" ), std::string::npos ) << again.out;

   const std::string a = ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string();
   const std::string b = ( fixtures_dir() / "valid" / "moveit2.log" ).string();
   ASSERT_EQ( run( { "merge", "-q", "-d", uri, a, b } ).status, 0 );
   const auto info = run( { "info", uri } );
   EXPECT_EQ( info.status, 0 ) << info.err;
   EXPECT_NE( info.out.find( "benchlog layout 1" ), std::string::npos ) << info.out;
   EXPECT_NE( info.out.find( "experiments: 2" ), std::string::npos ) << info.out;
   const auto json = run( { "info", "--format", "json", uri } );
   EXPECT_EQ( json.status, 0 );
   EXPECT_NE( json.out.find( "\"kind\":\"postgresql\"" ), std::string::npos ) << json.out;

   ASSERT_EQ( run( { "merge", "-q", "-d", ( dir / "a.db" ).string(), a } ).status, 0 );
   const auto name = sqlite_file( dir / "a.db" ).rows( "SELECT name FROM experiments" ).at( 0 ).at( 0 ).substr( 5 );
   const auto e = run( { "export", uri, "--to", "sqlite", "--experiment", name, "-o", ( dir / "only-a.db" ).string() } );
   ASSERT_EQ( e.status, 0 ) << e.err;
   expect_same_database( dir / "a.db", dir / "only-a.db" );
   const auto none = run( { "export", uri, "--to", "sqlite", "--experiment", "no such experiment", "-o", ( dir / "none.db" ).string() } );
   EXPECT_EQ( none.status, 1 ) << none.err;
   EXPECT_EQ( run( { "export", ( dir / "a.db" ).string(), "--to", "sqlite", "-o", ( dir / "x.db" ).string() } ).status, 2 );
}

// The tables benchlog creates in PostgreSQL have the columns of the SQLite ones, in
// their order and with their declared types: the fixed columns (one list,
// benchlog/reference_schema.hpp) right after `migrate`, and with a log's columns
// after the same merge into both.
TEST( Postgres, TablesHaveTheColumnsOfTheSqliteOnes )
{
   BENCHLOG_NEED_POSTGRES();
   namespace rs = benchlog::reference_schema;
   const temp_dir dir( "benchlog-pgtest-columns" );
   const std::string uri = cluster::shared().create_database( "columns" );
   ASSERT_EQ( run( { "migrate", uri } ).status, 0 );
   const std::pair< benchlog::storage::table, const rs::table* > tables[] = {
      { benchlog::storage::table::experiments, &rs::experiments }, { benchlog::storage::table::planner_configs, &rs::planner_configs },
      { benchlog::storage::table::enums, &rs::enums },             { benchlog::storage::table::runs, &rs::runs },
      { benchlog::storage::table::progress, &rs::progress } };
   // As sqlite_file::rows() shows them with `tag` "text:".
   const auto pg_columns = [ & ]( benchlog::storage::table t, const std::string& tag = {} ) {
      benchlog::postgres::connection c( uri );
      std::vector< std::vector< std::string > > out;
      for( const auto& k : benchlog::postgres::table_columns( c, t ) ) {
         out.push_back( { tag + k.name, tag + k.declared_type } );
      }
      return out;
   };
   for( const auto& [ t, reference ] : tables ) {
      std::vector< std::vector< std::string > > expected;
      for( const auto& k : *reference ) {
         expected.push_back( { k.name, k.declared_type } );
      }
      EXPECT_EQ( pg_columns( t ), expected ) << reference->name;
   }
   const std::string log = ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string();
   ASSERT_EQ( run( { "merge", "-q", "-d", uri, log } ).status, 0 );
   ASSERT_EQ( run( { "merge", "-q", "-d", ( dir / "a.db" ).string(), log } ).status, 0 );
   const sqlite_file db( dir / "a.db" );
   for( const auto& [ t, reference ] : tables ) {
      EXPECT_EQ( pg_columns( t, "text:" ), db.rows( std::string( "SELECT name, type FROM pragma_table_info('" ) + reference->name + "') ORDER BY cid" ) ) << reference->name;
   }
}

// Sends `signal` to every process of a cluster (the postmaster and its children: their
// working directory is its data folder).
void signal_cluster( const cluster& c, int signal )
{
   const fs::path data = fs::path( c.socket() ) / "data";
   for( const auto& e : fs::directory_iterator( "/proc" ) ) {
      const std::string name = e.path().filename().string();
      std::error_code ec;
      if( name.find_first_not_of( "0123456789" ) == std::string::npos && fs::read_symlink( e.path() / "cwd", ec ) == data ) {
         ::kill( pid_t( std::stol( name ) ), signal );
      }
   }
}

// The server stops (SIGSTOP to all its processes) while a writer sends a large log
// with COPY: the writer ends within BENCHLOG_PG_TIMEOUT (2 s here) plus a little,
// exit code 3, "no answer from the server"; once the server runs again the log is not
// there, and merging it again adds it (spec/database.md, "Timeouts").
TEST( Postgres, StoppedServerEndsAMergeInTime )
{
   BENCHLOG_NEED_POSTGRES();
   std::string why;
   auto own = cluster::start_private( why );
   ASSERT_TRUE( own ) << why;
   const temp_dir dir( "benchlog-pgtest-stopped" );
   const fs::path log = dir / "big.log";
   write_progress_log( log, "stopped", 30000, 10 );
   const std::string uri = own->create_database( "stopped" );
   const pid_t writer = spawn( { "merge", "-q", "-d", uri, log.string() }, dir / "out", dir / "err", { "BENCHLOG_PG_TIMEOUT=2" } );
   // Stopped as soon as the runs' COPY runs.
   const auto started = std::chrono::steady_clock::now();
   bool copying = false;
   for( int i = 0; i < 3000 && !copying; ++i ) {
      copying = scalar( uri, "SELECT count(*) FROM pg_stat_activity WHERE query LIKE 'COPY%' AND pid <> pg_backend_pid()" ) > 0;
      if( !copying ) {
         std::this_thread::sleep_for( std::chrono::milliseconds( 5 ) );
      }
   }
   std::cout << "COPY seen after " << std::chrono::duration< double >( std::chrono::steady_clock::now() - started ).count() << " s\n";
   signal_cluster( *own, SIGSTOP );
   const auto stopped = std::chrono::steady_clock::now();
   const int code = wait_for( writer );
   const double seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - stopped ).count();
   signal_cluster( *own, SIGCONT );
   ASSERT_TRUE( copying ) << "the writer's COPY was never seen: " << read_file( dir / "err" );
   EXPECT_EQ( code, 3 ) << read_file( dir / "err" );
   EXPECT_LT( seconds, 8 );
   std::cout << "merge ended " << seconds << " s after the server stopped\n";
   EXPECT_NE( read_file( dir / "err" ).find( "no answer from the server" ), std::string::npos ) << read_file( dir / "err" );
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM runs" ), 0 );
   const auto again = run( { "merge", "-q", "-d", uri, log.string() } );
   EXPECT_EQ( again.status, 0 ) << again.err;
   EXPECT_EQ( scalar( uri, "SELECT count(*) FROM runs" ), 30000 );
}

// A lock held by another session: the merge waits lock_timeout (PGOPTIONS sets it;
// 120 s by default), then stops with the server's message, exit code 3.
TEST( Postgres, LockHeldElsewhereEndsAMergeAfterLockTimeout )
{
   BENCHLOG_NEED_POSTGRES();
   const std::string uri = cluster::shared().create_database( "locked" );
   const auto log = ( fixtures_dir() / "valid" / "ompl-1.0.log" ).string();
   ASSERT_EQ( run( { "migrate", uri } ).status, 0 );
   PGconn* holder = PQconnectdb( uri.c_str() );
   ASSERT_EQ( PQstatus( holder ), CONNECTION_OK ) << PQerrorMessage( holder );
   PQclear( PQexec( holder, "BEGIN; LOCK TABLE runs IN ACCESS EXCLUSIVE MODE" ) );
   const auto start = std::chrono::steady_clock::now();
   const auto m = run( { "merge", "-q", "-d", uri, log }, { "PGOPTIONS=-c lock_timeout=1s" } );
   const double seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
   // benchlog's own default, seen from a session it opened.
   benchlog::postgres::connection c( uri );
   PGresult* r = PQexec( c.get(), "SHOW lock_timeout" );
   const std::string fallback = PQntuples( r ) == 1 ? PQgetvalue( r, 0, 0 ) : "";
   PQclear( r );
   PQclear( PQexec( holder, "ROLLBACK" ) );
   PQfinish( holder );
   EXPECT_EQ( m.status, 3 ) << m.err;
   EXPECT_NE( m.err.find( "lock timeout" ), std::string::npos ) << m.err;
   EXPECT_LT( seconds, 10 );
   EXPECT_EQ( fallback, "2min" );
   EXPECT_EQ( run( { "merge", "-q", "-d", uri, log } ).status, 0 );
}

}  // namespace
