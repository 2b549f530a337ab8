// `benchlog validate` as a user runs it (spec/errors.md, "Output" and "Exit codes"):
// exit codes, the text form with its caret, JSON, standard input, --strict.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "format_support.hpp"

namespace benchlog::test {
namespace {

process_result validate( const std::string& arguments, const fs::path& input = "/dev/null" )
{
   return run_shell( "timeout 60 " + shell_quote( benchlog_exe().string() ) + " validate " + arguments, { input } );
}

std::string fixture( const std::string& name )
{
   return shell_quote( ( fixtures_dir() / name ).string() );
}

TEST( cli_validate, exit_codes )
{
   temp_dir dir( "cli-exit" );
   EXPECT_EQ( validate( fixture( "valid/ompl-1.6-two-planners.log" ) ).status, 0 );
   EXPECT_EQ( validate( fixture( "valid/moveit2.log" ) ).status, 0 );   // warnings only
   EXPECT_EQ( validate( fixture( "invalid/count-runs-high.log" ) ).status, 1 );
   EXPECT_EQ( validate( fixture( "valid/moveit2.log" ) + " " + fixture( "invalid/empty.log" ) ).status, 1 );
   // Usage errors.
   EXPECT_EQ( validate( "" ).status, 2 );
   EXPECT_EQ( validate( "--no-such-option " + fixture( "valid/moveit2.log" ) ).status, 2 );
   EXPECT_EQ( validate( "--format xml " + fixture( "valid/moveit2.log" ) ).status, 2 );
   EXPECT_EQ( validate( "--dialect klingon " + fixture( "valid/moveit2.log" ) ).status, 2 );
   EXPECT_EQ( run_shell( shell_quote( benchlog_exe().string() ) + " no-such-command" ).status, 2 );
   EXPECT_EQ( validate( "--help" ).status, 0 );
   // An input that cannot be read is I/O (E001, exit 3), not a crash; the other logs are still checked.
   const auto missing = validate( shell_quote( ( dir / "missing.log" ).string() ) + " " + fixture( "invalid/count-runs-high.log" ) );
   EXPECT_EQ( missing.status, 3 );
   EXPECT_NE( missing.err.find( "[E001]" ), std::string::npos ) << missing.err;
   EXPECT_NE( missing.out.find( "count-runs-high.log: invalid" ), std::string::npos ) << missing.out;
   // A directory stands for its *.log files; one without any is I/O too.
   fs::create_directories( dir / "no-logs" );
   const auto directory = validate( shell_quote( ( dir / "no-logs" ).string() ) );
   EXPECT_EQ( directory.status, 3 );
   EXPECT_NE( directory.err.find( "is a directory without a *.log file" ), std::string::npos ) << directory.err;
}

// Every fixture through the executable: valid ones exit 0, each invalid one is
// reported invalid, strict ones exit 0, and 1 with --strict.
TEST( cli_validate, every_fixture )
{
   std::string valid;
   for( const auto& log : valid_fixtures() ) {
      valid += " " + shell_quote( log.string() );
   }
   const auto v = validate( "-q" + valid );
   EXPECT_EQ( v.status, 0 ) << v.err;
   EXPECT_TRUE( v.err.empty() ) << v.err;
   std::string invalid;
   const auto invalid_logs = invalid_fixtures();
   for( const auto& log : invalid_logs ) {
      invalid += " " + shell_quote( log.string() );
   }
   const auto i = validate( "--format json" + invalid );
   EXPECT_EQ( i.status, 1 );
   const auto j = nlohmann::json::parse( i.out );
   ASSERT_EQ( j.at( "files" ).size(), invalid_logs.size() );
   for( std::size_t k = 0; k < invalid_logs.size(); ++k ) {
      EXPECT_EQ( j[ "files" ][ k ][ "file" ], invalid_logs[ k ].string() );
      EXPECT_EQ( j[ "files" ][ k ][ "valid" ], false ) << label( invalid_logs[ k ] );
   }
   for( const auto& log : strict_fixtures() ) {
      EXPECT_EQ( validate( shell_quote( log.string() ) ).status, 0 ) << label( log );
      EXPECT_EQ( validate( "--strict " + shell_quote( log.string() ) ).status, 1 ) << label( log );
   }
}

// FILE:LINE:COL: error: message [CODE], the source line, a caret under the column.
TEST( cli_validate, text_format_with_caret )
{
   const std::string path = ( fixtures_dir() / "invalid" / "not-boolean.log" ).string();
   const auto r = validate( shell_quote( path ) );
   EXPECT_EQ( r.status, 1 );
   const std::string expected =
      path + ":34:23: error: '2' is not a BOOLEAN (0 or 1) for 'solved' [E303]\n"
      "36; 10.3398; 1.94679; 2; 6; 0.000281312; \n"
      "                      ^\n" +
      path + ":47:17: error: 'yes' is not a BOOLEAN (0 or 1) for 'solved' [E303]\n"
      "1.916034; 3437; yes; 0.11807; \n"
      "                ^\n";
   EXPECT_EQ( r.err, expected );
   EXPECT_EQ( r.out, path + ": invalid (ompl, 2 planners, 4 runs, 2 errors, 0 warnings)\n" );
   // Every diagnostic line has the form, and its caret stands under the column.
   const auto w = validate( fixture( "valid/moveit2.log" ) );
   const std::regex head( R"(^(.+):(\d+):(\d+): (error|warning): (.+) \[([EW]\d{3})\]$)" );
   std::istringstream lines( w.err );
   std::vector< std::string > all;
   for( std::string l; std::getline( lines, l ); ) {
      all.push_back( l );
   }
   ASSERT_EQ( all.size() % 3, 0u ) << w.err;
   ASSERT_GE( all.size(), 3u );
   for( std::size_t k = 0; k < all.size(); k += 3 ) {
      std::smatch m;
      ASSERT_TRUE( std::regex_match( all[ k ], m, head ) ) << all[ k ];
      EXPECT_EQ( m[ 4 ], "warning" );
      const std::size_t column = std::stoul( m[ 3 ] );
      EXPECT_EQ( all[ k + 2 ], std::string( column - 1, ' ' ) + "^" );
   }
}

// Control characters of the source line and of the message are escaped; the caret
// stands under the escaped text.
TEST( cli_validate, control_characters_are_escaped )
{
   const auto r = validate( fixture( "invalid/garbage-in-row.log" ) );
   EXPECT_EQ( r.status, 1 );
   for( const char c : r.err ) {
      const auto u = static_cast< unsigned char >( c );
      EXPECT_FALSE( ( u < 0x20 && c != '\n' ) || u == 0x7f ) << "raw control byte " << int( u ) << " in\n" << r.err;
   }
   EXPECT_NE( r.err.find( "36; 10.3398; \\x00" ), std::string::npos ) << r.err;
   EXPECT_NE( r.err.find( "\n             ^\n" ), std::string::npos ) << r.err;
}

TEST( cli_validate, json_format )
{
   const std::string bad = ( fixtures_dir() / "invalid" / "count-cells-low.log" ).string();
   const std::string good = ( fixtures_dir() / "valid" / "moveit2.log" ).string();
   const auto r = validate( "--format json " + shell_quote( bad ) + " " + shell_quote( good ) );
   EXPECT_EQ( r.status, 1 );
   EXPECT_TRUE( r.err.empty() ) << r.err;
   const auto j = nlohmann::json::parse( r.out );
   EXPECT_EQ( j.at( "valid" ), false );
   ASSERT_EQ( j.at( "files" ).size(), 2u );
   EXPECT_EQ( j[ "files" ][ 0 ][ "file" ], bad );
   EXPECT_EQ( j[ "files" ][ 0 ][ "valid" ], false );
   EXPECT_EQ( j[ "files" ][ 0 ][ "dialect" ], "ompl" );
   EXPECT_EQ( j[ "files" ][ 0 ][ "errors" ], 1 );
   EXPECT_EQ( j[ "files" ][ 1 ][ "valid" ], true );
   EXPECT_EQ( j[ "files" ][ 1 ][ "dialect" ], "moveit2" );
   EXPECT_EQ( j[ "files" ][ 1 ][ "planners" ], 2 );
   EXPECT_EQ( j[ "files" ][ 1 ][ "runs" ], 4 );
   const auto& diagnostics = j.at( "diagnostics" );
   ASSERT_EQ( diagnostics.size(), 6u );
   for( const auto& d : diagnostics ) {
      for( const char* field : { "file", "line", "column", "severity", "code", "message" } ) {
         EXPECT_TRUE( d.contains( field ) ) << field << " in " << d.dump();
      }
      EXPECT_TRUE( d[ "line" ].is_number_unsigned() );
      EXPECT_TRUE( d[ "column" ].is_number_unsigned() );
   }
   EXPECT_EQ( diagnostics[ 0 ][ "file" ], bad );
   EXPECT_EQ( diagnostics[ 0 ][ "line" ], 34 );
   EXPECT_EQ( diagnostics[ 0 ][ "column" ], 29 );
   EXPECT_EQ( diagnostics[ 0 ][ "severity" ], "error" );
   EXPECT_EQ( diagnostics[ 0 ][ "code" ], "E207" );
   EXPECT_EQ( diagnostics[ 1 ][ "severity" ], "warning" );
   // Binary garbage still gives valid JSON.
   const auto g = validate( "--format json " + fixture( "invalid/garbage-in-row.log" ) + " " + fixture( "invalid/garbage.log" ) );
   EXPECT_EQ( g.status, 1 );
   EXPECT_TRUE( nlohmann::json::accept( g.out ) ) << g.out;
}

TEST( cli_validate, standard_input )
{
   const auto ok = validate( "-", fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" );
   EXPECT_EQ( ok.status, 0 );
   EXPECT_EQ( ok.out, "<stdin>: valid (ompl, 2 planners, 4 runs, 0 errors, 0 warnings)\n" );
   const auto bad = validate( "-", fixtures_dir() / "invalid" / "count-runs-low.log" );
   EXPECT_EQ( bad.status, 1 );
   EXPECT_EQ( bad.err.rfind( "<stdin>:35:1: error: ", 0 ), 0u ) << bad.err;
   // Through a pipe, and empty.
   const auto piped = run_shell( "cat " + fixture( "invalid/missing-block-end.log" ) + " | timeout 60 " + shell_quote( benchlog_exe().string() ) + " validate -" );
   EXPECT_EQ( piped.status, 1 );
   EXPECT_NE( piped.err.find( "<stdin>:12:1: error: " ), std::string::npos ) << piped.err;
   const auto empty = validate( "-", fixtures_dir() / "invalid" / "empty.log" );
   EXPECT_EQ( empty.status, 1 );
   EXPECT_NE( empty.err.find( "[E002]" ), std::string::npos ) << empty.err;
}

TEST( cli_validate, strict )
{
   const std::string log = fixture( "valid/moveit1-1.1.log" );
   const auto plain = validate( log );
   EXPECT_EQ( plain.status, 0 );
   EXPECT_NE( plain.err.find( ": warning: " ), std::string::npos );
   const auto strict = validate( "--strict " + log );
   EXPECT_EQ( strict.status, 1 );
   EXPECT_EQ( strict.err.find( ": warning: " ), std::string::npos );
   EXPECT_NE( strict.err.find( ": error: " ), std::string::npos );
   EXPECT_EQ( validate( "--strict " + fixture( "valid/ompl-1.6-two-planners.log" ) ).status, 0 );
}

// The reference reader loops forever on a missing "|>>>"; benchlog reports it at once.
TEST( cli_validate, missing_block_end_never_hangs )
{
   for( const char* name : { "invalid/missing-block-end.log", "invalid/missing-block-end-at-eof.log", "invalid/crlf-missing-block-end.log", "invalid/truncated-setup.log" } ) {
      const auto r = run_shell( "timeout 10 " + shell_quote( benchlog_exe().string() ) + " validate " + fixture( name ) );
      EXPECT_EQ( r.status, 1 ) << name << " (124 = timed out)";
      EXPECT_NE( r.err.find( "[E104]" ), std::string::npos ) << r.err;
   }
}

TEST( cli_validate, several_logs_and_quiet )
{
   const auto r = validate( fixture( "valid/moveit2.log" ) + " " + fixture( "invalid/count-runs-low.log" ) );
   EXPECT_EQ( r.status, 1 );
   EXPECT_NE( r.out.find( "2 logs: 1 valid, 1 invalid; 1 error, 5 warnings\n" ), std::string::npos ) << r.out;
   const auto q = validate( "--quiet " + fixture( "valid/moveit2.log" ) + " " + fixture( "invalid/count-runs-low.log" ) );
   EXPECT_EQ( q.status, 1 );
   EXPECT_TRUE( q.out.empty() ) << q.out;
   EXPECT_EQ( q.err.find( ": warning: " ), std::string::npos );
   EXPECT_NE( q.err.find( ": error: " ), std::string::npos );
}

}  // namespace
}  // namespace benchlog::test
