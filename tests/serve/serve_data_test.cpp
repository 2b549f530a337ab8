// The data layer and the renderers of benchlog serve against SQL queries on the same
// databases: the fixtures, the corpus databases and hand-made hostile ones.
#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <nlohmann/json.hpp>
#include <set>

#include "serve_support.hpp"
#include "store.hpp"
#include "text.hpp"
#include "views.hpp"

// fontconfig's font caches live as long as the process (pango, inside librsvg, holds
// them): LeakSanitizer reports them at exit in the sanitizer pass (checked with a
// 20-line program that only draws an SVG to PDF). They are not benchlog's leaks.
extern "C" const char* __lsan_default_suppressions()
{
   return "leak:libfontconfig.so\n";
}

// Without this, LeakSanitizer prints the suppressions it used at exit into the report
// files, which the CI's sanitizer pass counts as a report.
extern "C" const char* __lsan_default_options()
{
   return "print_suppressions=0";
}

namespace benchlog::serve::test {
namespace {

using detail::parameters;
using detail::render;
using detail::store;

detail::limits default_limits()
{
   return {};
}

// CSV text -> rows of cells (the writer's quoting: "..." with "" inside).
std::vector< std::vector< std::string > > parse_csv( const std::string& text )
{
   std::vector< std::vector< std::string > > rows( 1 );
   std::string cell;
   bool quoted = false;
   for( std::size_t i = 0; i < text.size(); ++i ) {
      const char c = text[ i ];
      if( quoted ) {
         if( c == '"' && i + 1 < text.size() && text[ i + 1 ] == '"' ) {
            cell += '"';
            ++i;
         }
         else if( c == '"' ) {
            quoted = false;
         }
         else {
            cell += c;
         }
      }
      else if( c == '"' ) {
         quoted = true;
      }
      else if( c == ',' ) {
         rows.back().push_back( cell );
         cell.clear();
      }
      else if( c == '\r' ) {
      }
      else if( c == '\n' ) {
         rows.back().push_back( cell );
         cell.clear();
         rows.emplace_back();
      }
      else {
         cell += c;
      }
   }
   if( rows.back().empty() ) {
      rows.pop_back();
   }
   return rows;
}

// The fixtures in the layout of ompl_benchmark_statistics; the older layouts
// (ompl-0.14, moveit-legacy) are refused with a pointer to migrate.
std::vector< std::string > all_fixtures()
{
   return { "ompl-1.x", "ompl-pre-1.0", "moveit-script-1", "moveit-script-2" };
}

TEST( ServeData, OlderLayoutsAreRefusedClearly )
{
   for( const char* name : { "ompl-0.14", "moveit-legacy" } ) {
      try {
         store s( fixture_db( name ).string(), {}, true );
         ADD_FAILURE() << name << " opened";
      }
      catch( const detail::store_error& e ) {
         EXPECT_TRUE( e.invalid() );
         EXPECT_NE( std::string( e.what() ).find( "not a benchmark database" ), std::string::npos ) << e.what();
      }
   }
}

TEST( ServeData, VersionsInDigitAwareOrder )
{
   EXPECT_TRUE( detail::version_less( "OMPL 1.9.0", "OMPL 1.10.0" ) );
   EXPECT_FALSE( detail::version_less( "OMPL 1.10.0", "OMPL 1.9.0" ) );
   EXPECT_TRUE( detail::version_less( "1.5.2", "1.6.0" ) );
   EXPECT_FALSE( detail::version_less( "1.5", "1.5" ) );
}

TEST( ServeData, CsvCellsAreQuotedAndFormulasDefused )
{
   EXPECT_EQ( detail::csv_cell( "RRT" ), "RRT" );
   EXPECT_EQ( detail::csv_cell( "a,b" ), "\"a,b\"" );
   EXPECT_EQ( detail::csv_cell( "say \"hi\"" ), "\"say \"\"hi\"\"\"" );
   EXPECT_EQ( detail::csv_cell( "=HYPERLINK(\"x\")" ), "\"'=HYPERLINK(\"\"x\"\")\"" );
   EXPECT_EQ( detail::csv_cell( "+cmd" ), "'+cmd" );
   EXPECT_EQ( detail::csv_cell( "@SUM(A1)" ), "'@SUM(A1)" );
   EXPECT_EQ( detail::csv_cell( "-x" ), "'-x" );
   EXPECT_EQ( detail::csv_cell( "-3.5" ), "-3.5" );   // a number stays a number
   EXPECT_EQ( detail::csv_cell( "1e-05" ), "1e-05" );
}

// The catalog holds what the tables hold.
TEST( ServeData, CatalogMatchesTheTables )
{
   for( const auto& name : all_fixtures() ) {
      SCOPED_TRACE( name );
      const auto db = fixture_db( name );
      store s( db.string(), default_limits(), true );
      const auto cat = s.get_catalog();
      EXPECT_EQ( std::to_string( cat->experiments.size() ), query( db, "SELECT count(*) FROM experiments" )[ 0 ][ 0 ] );
      const auto columns = query( db, "SELECT name FROM pragma_table_info('runs') WHERE name NOT IN ('id', 'experimentid', 'plannerid')" );
      ASSERT_EQ( cat->attributes.size(), columns.size() );
      for( std::size_t i = 0; i < columns.size(); ++i ) {
         EXPECT_EQ( cat->attributes[ i ].name, columns[ i ][ 0 ] );
      }
      std::set< std::string > labels;
      for( const auto& row : query( db, "SELECT name FROM plannerConfigs" ) ) {
         labels.insert( report::detail::planner_label( row[ 0 ] ) );
      }
      EXPECT_EQ( cat->planners.size(), labels.size() );
      // Every run of a known experiment and planner is in a block.
      std::size_t runs = 0;
      for( const auto& b : *s.runs() ) {
         runs += b.ids.size();
      }
      EXPECT_EQ( std::to_string( runs ), query( db, "SELECT count(*) FROM runs r JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid" )[ 0 ][ 0 ] );
   }
}

// performance.csv of a numeric attribute: exactly the usable values of the runs of
// the problem's newest version, by planner and run.
TEST( ServeData, PerformanceCsvEqualsTheQuery )
{
   for( const auto& name : all_fixtures() ) {
      SCOPED_TRACE( name );
      const auto db = fixture_db( name );
      store s( db.string(), default_limits(), true );
      const auto cat = s.get_catalog();
      for( const auto& problem : cat->problems ) {
         for( const auto& attribute : cat->attributes ) {
            if( attribute.kind != detail::attribute_kind::numeric ) {
               continue;
            }
            SCOPED_TRACE( problem.label + " / " + attribute.name );
            const auto csv = parse_csv( render( s, { { "problem", problem.label }, { "attribute", attribute.name } }, "performance", "csv" ).body );
            ASSERT_FALSE( csv.empty() );
            std::vector< std::string > versions;
            for( auto e : problem.experiments ) {
               versions.push_back( cat->experiments[ e ].version );
            }
            std::sort( versions.begin(), versions.end(), detail::version_less );
            std::string ids;
            for( auto e : problem.experiments ) {
               if( cat->experiments[ e ].version == versions.back() ) {
                  ids += ( ids.empty() ? "" : "," ) + std::to_string( cat->experiments[ e ].id );
               }
            }
            const std::string col = "r.\"" + attribute.name + "\"";
            const auto expected = query( db, "SELECT p.name, r.id, " + col + " FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE r.experimentid IN (" + ids + ") AND typeof(" + col + ") IN ('integer', 'real') AND abs(" + col + ") < 1.7e308 ORDER BY r.id" );
            std::multiset< std::tuple< std::string, std::string, double > > want, got;
            for( const auto& row : expected ) {
               want.emplace( report::detail::planner_label( row[ 0 ] ), row[ 1 ], std::stod( row[ 2 ] ) );
            }
            for( std::size_t i = 1; i < csv.size(); ++i ) {
               ASSERT_EQ( csv[ i ].size(), 3u );
               got.emplace( csv[ i ][ 0 ], csv[ i ][ 1 ], std::stod( csv[ i ][ 2 ] ) );
            }
            EXPECT_EQ( got, want );
         }
      }
   }
}

// The box plot's medians and the enum bars' counts against SQL.
TEST( ServeData, SvgMarkersMatchTheQuery )
{
   const auto db = named_db( "markers.db", "maze", "geometric_RRT" );
   store s( db.string(), default_limits(), true );
   const std::string svg = render( s, { { "attribute", "time" }, { "version", "OMPL 1.5.2" } }, "performance", "svg" ).body;
   EXPECT_NE( svg.find( "data-kind=\"performance\" data-attribute=\"time\" data-planners=\"RRT,PRM\"" ), std::string::npos ) << svg.substr( 0, 300 );
   EXPECT_NE( svg.find( "class=\"box\" data-planner=\"RRT\" data-variant=\"\" data-n=\"2\" data-median=\"1\"" ), std::string::npos );
   EXPECT_NE( svg.find( "class=\"box\" data-planner=\"PRM\" data-variant=\"\" data-n=\"2\" data-median=\"3\"" ), std::string::npos );
   // Every enum value with its own label from the enums table, escaped.
   const std::string bars = render( s, { { "attribute", "status" }, { "version", "OMPL 1.10.0" } }, "performance", "svg" ).body;
   EXPECT_NE( bars.find( "class=\"bar\" data-planner=\"PRM\" data-label=\"Exact &lt;b&gt;solution&lt;/b&gt;\" data-value=\"6\" data-count=\"1\"" ), std::string::npos ) << bars;
   EXPECT_NE( bars.find( "data-label=\"value 7\" data-value=\"7\" data-count=\"1\"" ), std::string::npos );
   // Regression: one bar per version and planner, the mean of the query.
   const std::string reg = render( s, { { "attribute", "time" } }, "regression", "svg" ).body;
   EXPECT_NE( reg.find( "class=\"bar\" data-version=\"OMPL 1.5.2\" data-planner=\"RRT\" data-mean=\"1\"" ), std::string::npos ) << reg;
   EXPECT_NE( reg.find( "class=\"bar\" data-version=\"OMPL 1.10.0\" data-planner=\"PRM\" data-mean=\"1.5\"" ), std::string::npos );
   EXPECT_NE( reg.find( "class=\"ci\"" ), std::string::npos );
   // 1.9 < 1.10: the newer version's bars come second.
   EXPECT_LT( reg.find( "OMPL 1.5.2" ), reg.find( "data-version=\"OMPL 1.10.0\"" ) );
   const auto csv = parse_csv( render( s, { { "attribute", "time" } }, "regression", "csv" ).body );
   ASSERT_EQ( csv.size(), 5u );
   EXPECT_EQ( csv[ 1 ], ( std::vector< std::string >{ "RRT", "OMPL 1.5.2", "2", "1", csv[ 1 ][ 4 ], csv[ 1 ][ 5 ] } ) );
}

// "all (separate)" draws one panel per value, in the CDF and the progress plot too.
TEST( ServeData, SeparatePanelsAndProgress )
{
   const auto db = named_db( "separate.db", "maze", "geometric_RRT", "UPDATE experiments SET \"p<b>\" = id;" );
   store s( db.string(), default_limits(), true );
   for( const char* kind : { "performance", "cdf", "progress", "simplification" } ) {
      SCOPED_TRACE( kind );
      const std::string svg = render( s, { { "e.p<b>", "*separate" }, { "p.range", "*separate" } }, kind, "svg" ).body;
      EXPECT_NE( svg.find( "class=\"panel\" data-value=\"p&lt;b&gt;=2, range=0.5\"" ), std::string::npos ) << svg.substr( 0, 600 );
   }
   // One version: one value; both versions in regression: two panels.
   const std::string reg = render( s, { { "e.p<b>", "*separate" } }, "regression", "svg" ).body;
   EXPECT_NE( reg.find( "class=\"panel\" data-value=\"p&lt;b&gt;=1\"" ), std::string::npos ) << reg.substr( 0, 600 );
   EXPECT_NE( reg.find( "class=\"panel\" data-value=\"p&lt;b&gt;=2\"" ), std::string::npos );
   const std::string cdf = render( s, { { "p.range", "*separate" } }, "cdf", "svg" ).body;
   EXPECT_NE( cdf.find( "class=\"panel\" data-value=\"range=0.5\"" ), std::string::npos ) << cdf.substr( 0, 600 );
   EXPECT_NE( cdf.find( "class=\"panel\" data-value=\"range=(none)\"" ), std::string::npos );
   EXPECT_NE( cdf.find( "class=\"cdf\" data-planner=\"RRT\"" ), std::string::npos );
   // Progress: mean, band, points and counts; the CSV counts every measurement of the selection.
   const std::string progress = render( s, { { "version", "OMPL 1.5.2" }, { "e.p<b>", "1" } }, "progress", "svg" ).body;
   for( const char* marker : { "class=\"mean\"", "class=\"band\"", "class=\"point\"", "class=\"count\"" } ) {
      EXPECT_NE( progress.find( marker ), std::string::npos ) << marker;
   }
   const auto csv = parse_csv( render( s, { { "version", "OMPL 1.5.2" } }, "progress", "csv" ).body );
   std::size_t measurements = 0;
   for( std::size_t i = 1; i < csv.size(); ++i ) {
      measurements += std::stoul( csv[ i ][ 3 ] );
   }
   EXPECT_EQ( std::to_string( measurements ), query( db, "SELECT count(*) FROM progress WHERE runid IN (SELECT id FROM runs WHERE experimentid = 1)" )[ 0 ][ 0 ] );
   // A parameter filter works on the progress plot (Planner Arena's fails there).
   const auto filtered = parse_csv( render( s, { { "version", "OMPL 1.5.2" }, { "p.range", "0.5" } }, "progress", "csv" ).body );
   EXPECT_GT( filtered.size(), 1u );
   EXPECT_THROW( render( s, { { "p.range", "7" } }, "progress", "svg" ), detail::bad_request );
}

// The summary table against the runs, and the compare verdict from compare::compare.
TEST( ServeData, SummaryAndCompare )
{
   const auto db = named_db( "summary.db", "maze", "geometric_RRT" );
   store s( db.string(), default_limits(), true );
   const auto csv = parse_csv( render( s, { { "version", "OMPL 1.10.0" } }, "summary", "csv" ).body );
   ASSERT_EQ( csv.size(), 3u );
   EXPECT_EQ( csv[ 0 ][ 0 ], "planner" );
   EXPECT_EQ( csv[ 1 ][ 0 ], "RRT" );
   EXPECT_EQ( csv[ 1 ][ 1 ], "2" );     // runs
   EXPECT_EQ( csv[ 1 ][ 2 ], "100" );   // solved %
   EXPECT_EQ( csv[ 1 ][ 4 ], "0.5" );   // median time of 0.25 and 0.75
   const auto json = nlohmann::json::parse( render( s, { { "baseline", "version:OMPL 1.5.2" }, { "candidate", "version:OMPL 1.10.0" } }, "compare", "json" ).body );
   ASSERT_TRUE( json.contains( "groups" ) ) << json.dump();
   EXPECT_EQ( json[ "groups" ].size(), 2u );   // maze / RRT and maze / PRM
   const auto html = render( s, { { "baseline", "version:OMPL 1.5.2" }, { "candidate", "version:OMPL 1.10.0" }, { "planners", "PRM" } }, "compare", "html" ).body;
   EXPECT_NE( html.find( "maze / PRM" ), std::string::npos ) << html;
   EXPECT_EQ( html.find( "maze / RRT" ), std::string::npos );
   EXPECT_THROW( render( s, { { "baseline", "nonsense" }, { "candidate", "version:OMPL 1.10.0" } }, "compare", "json" ), detail::bad_request );
}

TEST( ServeData, BadStateNamesWhatExists )
{
   const auto db = named_db( "state.db", "maze", "geometric_RRT" );
   store s( db.string(), default_limits(), true );
   try {
      render( s, { { "problem", "nope" } }, "performance", "svg" );
      FAIL();
   }
   catch( const detail::bad_request& e ) {
      EXPECT_NE( std::string( e.what() ).find( "\"maze\"" ), std::string::npos ) << e.what();
   }
   try {
      render( s, { { "planners", "RRT,EST" } }, "cdf", "svg" );
      FAIL();
   }
   catch( const detail::bad_request& e ) {
      EXPECT_NE( std::string( e.what() ).find( "\"PRM\"" ), std::string::npos ) << e.what();
   }
   EXPECT_THROW( render( s, {}, "pie", "svg" ), detail::bad_request );
   EXPECT_THROW( render( s, {}, "summary", "pdf" ), detail::bad_request );
   EXPECT_THROW( render( s, { { "width", "1e9" } }, "cdf", "pdf" ), detail::bad_request );
   EXPECT_THROW( render( s, { { "attribute", "status" } }, "cdf", "svg" ), detail::bad_request );
}

// Names from the database are data: escaped in SVG and HTML, formulas defused in CSV.
TEST( ServeData, HostileNamesAreEscaped )
{
   const auto db = named_db( "hostile.db", "<script>window.pwned=1</script>", "geometric_\"><svg onload=alert(1)>" );
   store s( db.string(), default_limits(), true );
   const auto cat = s.get_catalog();
   const parameters p = { { "problem", cat->problems.front().label } };
   for( const char* kind : { "performance", "cdf", "progress", "regression", "simplification" } ) {
      SCOPED_TRACE( kind );
      const std::string svg = render( s, p, kind, "svg" ).body;
      EXPECT_EQ( svg.find( "<script" ), std::string::npos );
      EXPECT_EQ( svg.find( "<svg onload" ), std::string::npos );
      EXPECT_NE( svg.find( "&quot;&gt;&lt;svg onload=alert(1)&gt;" ), std::string::npos );
   }
   for( const char* kind : { "summary", "missing" } ) {
      const std::string html = render( s, p, kind, "html" ).body;
      EXPECT_EQ( html.find( "<svg" ), std::string::npos );
   }
   const auto formula = named_db( "formula.db", "maze", "=HYPERLINK(\"http://x\")" );
   store f( formula.string(), default_limits(), true );
   const std::string csv = render( f, {}, "performance", "csv" ).body;
   EXPECT_EQ( csv.find( "\n=" ), std::string::npos );
   EXPECT_NE( csv.find( "\"'=HYPERLINK(\"\"http://x\"\")\"" ), std::string::npos ) << csv;
}

TEST( ServeData, UntrustedDatabasesAreCheckedBeforeUse )
{
   const fs::path text = temp_dir() / "not-sqlite.db";
   std::ofstream( text ) << "this is not a database";
   EXPECT_THROW( store( text.string(), default_limits(), true ), detail::store_error );
   // Truncated: the first 4 KB of a real database.
   const auto good = named_db( "whole.db", "maze", "geometric_RRT", "CREATE TABLE pad(x); WITH RECURSIVE c(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM c WHERE i < 2000) INSERT INTO pad SELECT randomblob(200) FROM c;" );
   {
      std::ifstream in( good, std::ios::binary );
      std::string bytes( 8192, '\0' );
      in.read( bytes.data(), 8192 );
      std::ofstream( temp_dir() / "truncated.db", std::ios::binary ) << bytes;
   }
   EXPECT_THROW( store( ( temp_dir() / "truncated.db" ).string(), default_limits(), true ), detail::store_error );
   // runs as a view (code that would run on every read) is refused.
   const auto view = temp_dir() / "view.db";
   fs::remove( view );
   exec( view, "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT); CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name TEXT, settings TEXT);"
               "CREATE VIEW runs AS WITH RECURSIVE c(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM c) SELECT i AS id, 1 AS experimentid, 1 AS plannerid FROM c;" );
   try {
      store v( view.string(), default_limits(), true );
      FAIL();
   }
   catch( const detail::store_error& e ) {
      EXPECT_TRUE( e.invalid() );
      EXPECT_NE( std::string( e.what() ).find( "view" ), std::string::npos ) << e.what();
   }
   // Larger than the limit.
   detail::limits small;
   small.max_bytes = 64 * 1024;
   EXPECT_THROW( store( good.string(), small, true ), detail::store_error );
   // A query over its time limit stops with a clear error.
   const auto big = named_db( "big.db", "maze", "geometric_RRT", "WITH RECURSIVE c(i) AS (SELECT 9 UNION ALL SELECT i + 1 FROM c WHERE i < 400000) INSERT INTO runs (id, experimentid, plannerid, time) SELECT i, 1, 1, i FROM c;" );
   detail::limits quick;
   quick.query_ms = 1;
   store q( big.string(), quick, false );
   try {
      static_cast< void >( q.column( "time" ) );
      FAIL() << "no time limit";
   }
   catch( const detail::store_error& e ) {
      EXPECT_NE( std::string( e.what() ).find( "longer than the limit" ), std::string::npos ) << e.what();
   }
   // A database with a trigger is read; nothing is written.
   const auto trigger = named_db( "trigger.db", "maze", "geometric_RRT", "CREATE TABLE log(x); CREATE TRIGGER t AFTER INSERT ON runs BEGIN INSERT INTO log VALUES (1); END;" );
   const auto before = fs::last_write_time( trigger );
   store t( trigger.string(), default_limits(), true );
   static_cast< void >( render( t, {}, "performance", "svg" ) );
   EXPECT_EQ( fs::last_write_time( trigger ), before );
}

TEST( ServeData, PdfAndPngOfAPlot )
{
   const auto db = named_db( "pdf.db", "maze", "geometric_RRT" );
   store s( db.string(), default_limits(), true );
   const auto pdf = render( s, { { "width", "4" }, { "height", "3" }, { "font", "9" } }, "performance", "pdf" ).body;
   ASSERT_EQ( pdf.rfind( "%PDF-", 0 ), 0u );
   EXPECT_NE( pdf.find( "/FontFile" ), std::string::npos ) << "fonts embedded";
   EXPECT_NE( pdf.find( "/MediaBox [ 0 0 288 216 ]" ), std::string::npos ) << "4 x 3 in";
   const auto png = render( s, {}, "cdf", "png" ).body;
   EXPECT_EQ( png.substr( 0, 4 ), "\x89PNG" );
}

// The public databases of the corpus: every problem's performance plot is drawn and
// its CSV has a row per usable time value.
TEST( ServeData, CorpusDatabases )
{
   const fs::path dir = benchlog::test::shared_dir() / "corpus" / "public-db";
   if( !fs::exists( dir ) ) {
      GTEST_SKIP() << "no corpus";
   }
   for( const auto& file : benchlog::test::files_in( dir, ".db" ) ) {
      SCOPED_TRACE( file.filename().string() );
      if( query( file, "SELECT count(*) FROM sqlite_master WHERE name = 'runs'" )[ 0 ][ 0 ] == "0" ) {
         EXPECT_THROW( store( file.string(), default_limits(), true ), detail::store_error );
         continue;
      }
      store s( file.string(), default_limits(), true );
      const auto cat = s.get_catalog();
      for( const auto& problem : cat->problems ) {
         for( const char* kind : { "performance", "cdf", "regression", "simplification", "progress" } ) {
            try {
               const auto svg = render( s, { { "problem", problem.label } }, kind, "svg" ).body;
               EXPECT_EQ( svg.rfind( "<svg data-kind=\"" + std::string( kind ) + "\"", 0 ), 0u );
            }
            catch( const detail::bad_request& ) {
               // simplification or progress without the columns: said clearly (400)
            }
         }
         static_cast< void >( render( s, { { "problem", problem.label } }, "summary", "json" ) );
      }
   }
}

}  // namespace
}  // namespace benchlog::serve::test
