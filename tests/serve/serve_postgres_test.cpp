// benchlog serve on a live PostgreSQL database: runs that `benchlog merge` adds while
// the server runs appear without a restart, and the plots equal those of the same
// logs in SQLite.
#include <thread>

#include "pg_support.hpp"
#include "store.hpp"
#include "views.hpp"

namespace benchlog::serve::test {
namespace {

namespace pg = benchlog::test::pg;

TEST( ServePostgres, NewRunsAppearWithoutARestart )
{
   auto& cluster = pg::cluster::shared();
   if( !cluster.available() ) {
      GTEST_SKIP() << cluster.why();
   }
   const std::string uri = cluster.create_database( "serve_live" );
   const auto logs = benchlog::test::fixtures_dir() / "valid";
   const auto first = pg::run( { "merge", "-q", "-d", uri, ( logs / "ompl-0.9.0.log" ).string() } );
   ASSERT_EQ( first.status, 0 ) << first.err;
   detail::store s( uri, {}, false );
   EXPECT_TRUE( s.postgresql() );
   EXPECT_EQ( s.get_catalog()->experiments.size(), 1u );
   const auto before = detail::render( s, {}, "performance", "csv" ).body;
   const auto second = pg::run( { "merge", "-q", "-d", uri, ( logs / "edge-crlf.log" ).string() } );
   ASSERT_EQ( second.status, 0 ) << second.err;
   std::this_thread::sleep_for( std::chrono::milliseconds( 1100 ) );
   s.refresh();
   EXPECT_EQ( s.get_catalog()->experiments.size(), 2u );
   // The same logs in SQLite give the same CSV.
   const pg::temp_dir dir( "benchlog-pgtest-serve-live" );
   const auto sqlite = dir / "live.db";
   const auto both = pg::run( { "merge", "-q", "-d", sqlite.string(), ( logs / "ompl-0.9.0.log" ).string(), ( logs / "edge-crlf.log" ).string() } );
   ASSERT_EQ( both.status, 0 ) << both.err;
   detail::store l( sqlite.string(), {}, false );
   // Run ids differ (PostgreSQL hands them out in batches): compare without them.
   const auto without_ids = []( const std::string& csv ) {
      std::string out;
      std::size_t start = 0;
      while( start < csv.size() ) {
         const auto end = csv.find( '\n', start );
         const std::string line = csv.substr( start, end - start );
         const auto a = line.find( ',' );
         const auto b = line.find( ',', a + 1 );
         out += line.substr( 0, a ) + line.substr( b ) + "\n";
         start = end + 1;
      }
      return out;
   };
   for( const auto& problem : l.get_catalog()->problems ) {
      const detail::parameters p = { { "problem", problem.label } };
      EXPECT_EQ( without_ids( detail::render( s, p, "performance", "csv" ).body ), without_ids( detail::render( l, p, "performance", "csv" ).body ) ) << problem.label;
      EXPECT_EQ( detail::render( s, p, "summary", "json" ).body, detail::render( l, p, "summary", "json" ).body ) << problem.label;
   }
   EXPECT_FALSE( before.empty() );
}

}  // namespace
}  // namespace benchlog::serve::test
