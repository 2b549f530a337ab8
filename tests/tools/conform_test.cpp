// `benchlog conform`: verdicts on logs of every dialect and on broken logs.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using benchlog::test::fixtures_dir;
using benchlog::test::shared_dir;

struct outcome {
   int status = -1;
   std::string out;
   std::string err;
};

outcome conform( std::vector< std::string > args )
{
   args.insert( args.begin(), "conform" );
   std::ostringstream out;
   std::ostringstream err;
   outcome o;
   o.status = benchlog::cli::run( args, out, err );
   o.out = out.str();
   o.err = err.str();
   return o;
}

nlohmann::json conform_json( const fs::path& log, std::vector< std::string > options = {} )
{
   options.push_back( "--format" );
   options.push_back( "json" );
   options.push_back( log.string() );
   const outcome o = conform( options );
   return nlohmann::json::parse( o.out );
}

std::vector< std::string > codes_of( const nlohmann::json& file )
{
   std::vector< std::string > codes;
   for( const auto& d : file.at( "diagnostics" ) ) {
      codes.push_back( d.at( "code" ) );
   }
   return codes;
}

bool contains( const std::vector< std::string >& v, const std::string& s )
{
   return std::find( v.begin(), v.end(), s ) != v.end();
}

fs::path dialect( const std::string& name )
{
   return shared_dir() / "corpus" / "dialects" / name;
}

#define REQUIRE_CORPUS()                              \
   if( !benchlog::test::have_shared_corpus() ) {      \
      GTEST_SKIP() << "shared corpus not available"; \
   }

// What conform says of each dialect sample: exit code by default, with --strict,
// and the codes that must be among the diagnostics.
struct expectation {
   const char* file;
   int plain;
   int strict;
   std::vector< std::string > codes;
};

const std::vector< expectation > dialect_expectations = {
   { "ompl-1.5.2.log", 0, 0, { "W410" } },               // written by OMPL 1.5.2: passes
   { "edge_crlf.log", 0, 0, { "W412" } },
   { "edge_empty_cpuinfo.log", 0, 0, {} },
   { "edge_enum10.log", 0, 0, {} },
   { "edge_expname_spaces.log", 0, 0, { "W405" } },
   { "edge_no_eof_nl.log", 0, 0, { "W413" } },
   { "edge_pre10.log", 0, 1, { "W411" } },               // no version line: Planner Arena cannot tell versions
   { "edge_zero_runs.log", 0, 0, { "W423" } },
   { "edge_dashname.log", 0, 0, { "W404" } },
   { "edge_dotname.log", 0, 0, { "W404" } },
   { "edge_setup_nonl.log", 0, 0, { "W402" } },
   { "edge_untyped_expprops.log", 0, 0, { "W403" } },
   { "edge_no_trailing.log", 0, 0, { "W401" } },
   { "edge_dupcol.log", 1, 1, { "E211" } },               // broken: fails
   { "moveit1.log", 0, 1, { "W418", "W407" } },          // DBL_MAX stand-ins mislead Planner Arena
   { "moveit_legacy.log", 0, 0, { "W415" } },
   { "benninge.log", 0, 0, { "W416" } },
};

TEST( conform, dialect_samples )
{
   REQUIRE_CORPUS();
   for( const auto& e : dialect_expectations ) {
      SCOPED_TRACE( e.file );
      const fs::path log = dialect( e.file );
      if( !fs::exists( log ) ) {
         continue;
      }
      EXPECT_EQ( conform( { log.string() } ).status, e.plain );
      EXPECT_EQ( conform( { "--strict", log.string() } ).status, e.strict );
      const auto json = conform_json( log );
      const auto codes = codes_of( json.at( "files" ).at( 0 ) );
      for( const auto& c : e.codes ) {
         EXPECT_TRUE( contains( codes, c ) ) << c;
      }
      EXPECT_EQ( json.at( "pass" ), e.plain == 0 );
   }
}

// Every log OMPL wrote, from the public repositories, passes even --strict.
TEST( conform, public_ompl_logs_pass )
{
   REQUIRE_CORPUS();
   std::size_t checked = 0;
   for( const auto& log : benchlog::test::files_in( shared_dir() / "corpus" / "public", ".log" ) ) {
      const auto json = conform_json( log, { "--strict" } );
      const auto& file = json.at( "files" ).at( 0 );
      if( file.at( "dialect" ) != "ompl" ) {
         continue;
      }
      SCOPED_TRACE( log.filename().string() );
      ++checked;
      EXPECT_EQ( file.at( "verdict" ), "pass" );
      for( const auto& code : codes_of( file ) ) {
         EXPECT_TRUE( code == "W410" || code == "W405" ) << code;
      }
   }
   EXPECT_GE( checked, 10u );
}

// Every log of the corpus, whatever its dialect (MoveIt legacy, robowflex, ...,
// and samples added later): without errors it passes the default grade.
TEST( conform, corpus_logs_without_errors_pass )
{
   REQUIRE_CORPUS();
   auto logs = benchlog::test::files_in( shared_dir() / "corpus" / "public", ".log" );
   for( const auto& log : benchlog::test::files_in( shared_dir() / "corpus" / "dialects", ".log" ) ) {
      logs.push_back( log );
   }
   for( const auto& log : logs ) {
      const auto json = conform_json( log );
      const auto& file = json.at( "files" ).at( 0 );
      SCOPED_TRACE( log.filename().string() );
      if( file.at( "errors" ) == 0 && file.at( "impacts" ).at( "merge" ) == 0 ) {
         EXPECT_EQ( file.at( "verdict" ), "pass" );
      }
      else {
         EXPECT_EQ( file.at( "verdict" ), "fail" );
      }
   }
}

// The valid fixtures of the validator's suite: the logs OMPL wrote pass; every
// other one has no error, so its verdict follows from its worst warning.
TEST( conform, valid_fixtures )
{
   for( const auto& log : benchlog::test::files_in( fixtures_dir() / "valid", ".log" ) ) {
      SCOPED_TRACE( log.filename().string() );
      const auto json = conform_json( log );
      const auto& file = json.at( "files" ).at( 0 );
      EXPECT_EQ( file.at( "errors" ), 0 );
      const bool breaks_merge = file.at( "impacts" ).at( "merge" ).get< int >() > 0;
      EXPECT_EQ( file.at( "verdict" ), breaks_merge ? "fail" : "pass" );
      if( log.filename().string().rfind( "ompl-", 0 ) == 0 ) {
         EXPECT_EQ( file.at( "verdict" ), "pass" );
      }
   }
}

// The invalid fixtures of the validator's own suite all fail.
TEST( conform, invalid_fixtures_fail )
{
   for( const auto& log : benchlog::test::files_in( fixtures_dir() / "invalid", ".log" ) ) {
      SCOPED_TRACE( log.filename().string() );
      const auto json = conform_json( log );
      const auto& file = json.at( "files" ).at( 0 );
      if( file.at( "errors" ) > 0 ) {
         EXPECT_EQ( file.at( "verdict" ), "fail" );
      }
   }
}

// fixtures/conform/<worst impact>_<code>_<what>.log: the name says the verdict.
struct graded_fixture {
   fs::path path;
   std::string impact;   // "clean" for no diagnostics
   std::string code;
};

std::vector< graded_fixture > graded_fixtures()
{
   static const std::vector< std::string > impacts = { "invalid", "merge", "planner_arena", "reference", "style", "clean" };
   std::vector< graded_fixture > out;
   for( const auto& log : benchlog::test::files_in( fixtures_dir() / "conform", ".log" ) ) {
      const std::string name = log.stem().string();
      for( const auto& i : impacts ) {
         if( name.rfind( i + "_", 0 ) == 0 ) {
            const std::string rest = name.substr( i.size() + 1 );
            out.push_back( { log, i, i == "clean" ? std::string() : rest.substr( 0, rest.find( '_' ) ) } );
         }
      }
   }
   return out;
}

TEST( conform, graded_fixtures )
{
   const auto fixtures = graded_fixtures();
   ASSERT_GE( fixtures.size(), 15u );
   const std::vector< std::string > order = { "invalid", "merge", "planner_arena", "reference", "style", "clean" };
   const auto rank = [ & ]( const std::string& i ) { return std::size_t( std::find( order.begin(), order.end(), i ) - order.begin() ); };
   for( const auto& f : fixtures ) {
      SCOPED_TRACE( f.path.filename().string() );
      const auto json = conform_json( f.path );
      const auto& file = json.at( "files" ).at( 0 );
      EXPECT_EQ( file.at( "worst" ).is_null() ? std::string( "clean" ) : file.at( "worst" ).get< std::string >(), f.impact );
      if( !f.code.empty() ) {
         EXPECT_TRUE( contains( codes_of( file ), f.code ) ) << f.code;
      }
      else {
         EXPECT_TRUE( file.at( "diagnostics" ).empty() );
      }
      // The verdict under each threshold follows from the worst impact alone.
      for( const std::string threshold : { "invalid", "merge", "planner_arena", "reference", "style" } ) {
         const outcome o = conform( { "--quiet", "--fail-on", threshold, f.path.string() } );
         EXPECT_EQ( o.status, rank( f.impact ) <= rank( threshold ) ? 1 : 0 ) << "--fail-on " << threshold << "\n" << o.out;
      }
      EXPECT_EQ( conform( { f.path.string() } ).status, rank( f.impact ) <= rank( "merge" ) ? 1 : 0 );
      EXPECT_EQ( conform( { "--strict", f.path.string() } ).status, rank( f.impact ) <= rank( "planner_arena" ) ? 1 : 0 );
   }
}

// A log cut at any line boundary before its end is broken, and fails.
TEST( conform, every_truncation_fails )
{
   const fs::path base = fixtures_dir() / "conform" / "clean_base.log";
   std::ifstream in( base, std::ios::binary );
   const std::string text( ( std::istreambuf_iterator< char >( in ) ), std::istreambuf_iterator< char >() );
   ASSERT_FALSE( text.empty() );
   const fs::path dir = benchlog::test::binary_dir() / "tests" / "tools" / "truncated";
   fs::create_directories( dir );
   std::size_t cuts = 0;
   for( std::size_t end = text.find( '\n' ); end + 1 < text.size(); end = text.find( '\n', end + 1 ) ) {
      const fs::path cut = dir / ( "cut" + std::to_string( end ) + ".log" );
      std::ofstream( cut, std::ios::binary ) << text.substr( 0, end + 1 );
      const outcome o = conform( { "--quiet", cut.string() } );
      EXPECT_EQ( o.status, 1 ) << "cut after byte " << end << ": " << o.out;
      ++cuts;
   }
   EXPECT_GT( cuts, 30u );
   // Without its final newline the log is whole: only a style warning.
   const fs::path whole = dir / "no_final_newline.log";
   std::ofstream( whole, std::ios::binary ) << text.substr( 0, text.size() - 1 );
   EXPECT_EQ( conform( { whole.string() } ).status, 0 );
}

TEST( conform, json_report )
{
   const fs::path bad = fixtures_dir() / "conform" / "merge_W422_untyped_property.log";
   const fs::path good = fixtures_dir() / "conform" / "style_W410_empty_version.log";
   const outcome o = conform( { "--format", "json", good.string(), bad.string() } );
   EXPECT_EQ( o.status, 1 );
   const auto json = nlohmann::json::parse( o.out );
   EXPECT_EQ( json.at( "pass" ), false );
   EXPECT_EQ( json.at( "fail_on" ), "merge" );
   EXPECT_EQ( json.at( "logs" ), 2 );
   EXPECT_EQ( json.at( "failed" ), 1 );
   const auto& files = json.at( "files" );
   ASSERT_EQ( files.size(), 2u );
   EXPECT_EQ( files[ 0 ].at( "verdict" ), "pass" );
   EXPECT_EQ( files[ 1 ].at( "verdict" ), "fail" );
   EXPECT_EQ( files[ 1 ].at( "impacts" ).at( "merge" ), 1 );
   for( const auto& f : files ) {
      for( const auto& d : f.at( "diagnostics" ) ) {
         EXPECT_GT( d.at( "line" ).get< int >(), 0 );
         EXPECT_FALSE( d.at( "fix" ).get< std::string >().empty() );
         EXPECT_FALSE( d.at( "summary" ).get< std::string >().empty() );
         EXPECT_FALSE( d.at( "message" ).get< std::string >().empty() );
         const std::string code = d.at( "code" );
         EXPECT_TRUE( code.size() == 4 && ( code[ 0 ] == 'E' || code[ 0 ] == 'W' ) ) << code;
      }
   }
   EXPECT_EQ( files[ 1 ].at( "diagnostics" ).at( 0 ).at( "impact" ), "merge" );
   EXPECT_EQ( files[ 1 ].at( "diagnostics" ).at( 0 ).at( "fix" ), "write '<name> <TYPE>'" );
}

TEST( conform, text_report )
{
   const fs::path bad = fixtures_dir() / "conform" / "invalid_E206_run_count.log";
   const outcome o = conform( { bad.string() } );
   EXPECT_EQ( o.status, 1 );
   EXPECT_NE( o.out.find( "[E206]" ), std::string::npos ) << o.out;
   EXPECT_NE( o.out.find( "  impact: invalid" ), std::string::npos ) << o.out;
   EXPECT_NE( o.out.find( "  fix: make '<n> runs' match the rows" ), std::string::npos ) << o.out;
   EXPECT_NE( o.out.find( bad.string() + ": FAIL" ), std::string::npos ) << o.out;

   const fs::path good = fixtures_dir() / "conform" / "clean_base.log";
   const outcome q = conform( { "-q", good.string(), good.string() } );
   EXPECT_EQ( q.status, 0 );
   EXPECT_NE( q.out.find( good.string() + ": PASS; ompl, 1 planner, 2 runs" ), std::string::npos ) << q.out;
   EXPECT_NE( q.out.find( "2 logs: 2 pass, 0 fail" ), std::string::npos ) << q.out;
}

TEST( conform, usage_and_io )
{
   EXPECT_EQ( conform( {} ).status, 2 );
   const std::string log = ( fixtures_dir() / "conform" / "clean_base.log" ).string();
   EXPECT_EQ( conform( { "--fail-on", "nothing", log } ).status, 2 );
   EXPECT_EQ( conform( { "--strict", "--fail-on", "style", log } ).status, 2 );
   EXPECT_EQ( conform( { "--fail-on", "planner-arena", log } ).status, 0 );
   EXPECT_EQ( conform( { "--help" } ).status, 0 );
   const outcome missing = conform( { "/nonexistent/benchlog/missing.log" } );
   EXPECT_EQ( missing.status, 3 );
   EXPECT_NE( missing.out.find( "FAIL" ), std::string::npos );
}

}  // namespace
