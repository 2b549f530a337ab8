// The fixtures of fixtures/valid and fixtures/invalid against their expected
// diagnostics (fixtures/README.md), their CRLF variants, every truncation of the
// valid ones, the limits, and the dialect each hand-written sample is detected as.
#include <gtest/gtest.h>

#include <sstream>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "benchlog/diagnostic.hpp"
#include "benchlog/validator.hpp"
#include "format_support.hpp"

namespace benchlog::test {
namespace {

void expect_matches( const fs::path& log, const validation_report& report, const expectation& e )
{
   EXPECT_EQ( joined( positions_and_codes( report ) ), joined( e.diagnostics ) ) << "diagnostics of " << label( log ) << " (LINE:COLUMN CODE)";
   if( e.dialect ) {
      EXPECT_EQ( to_string( report.detected ), *e.dialect ) << label( log );
   }
}

TEST( fixtures, valid_logs_have_no_error )
{
   const auto logs = valid_fixtures();
   ASSERT_GE( logs.size(), 30u );
   for( const auto& log : logs ) {
      SCOPED_TRACE( label( log ) );
      const auto report = validate_file( log.string() );
      EXPECT_EQ( report.errors, 0u ) << joined( positions_and_codes( report ) );
      if( const auto e = read_expected( log ) ) {
         expect_matches( log, report, *e );
      }
   }
}

TEST( fixtures, invalid_logs_give_the_expected_errors )
{
   const auto logs = invalid_fixtures();
   ASSERT_GE( logs.size(), 60u );
   for( const auto& log : logs ) {
      SCOPED_TRACE( label( log ) );
      const auto e = read_expected( log );
      ASSERT_TRUE( e ) << label( log ) << " has no .expected file";
      const auto report = validate_file( log.string() );
      EXPECT_GT( report.errors, 0u );
      EXPECT_FALSE( report.valid() );
      expect_matches( log, report, *e );
   }
}

// Valid logs with a warning of impact "merge": accepted, but not with --strict.
TEST( fixtures, strict_logs_fail_only_with_strict )
{
   const auto logs = strict_fixtures();
   ASSERT_GE( logs.size(), 3u );
   for( const auto& log : logs ) {
      SCOPED_TRACE( label( log ) );
      const auto e = read_expected( log );
      ASSERT_TRUE( e );
      const auto report = validate_file( log.string() );
      EXPECT_EQ( report.errors, 0u );
      expect_matches( log, report, *e );
      EXPECT_TRUE( std::any_of( report.diagnostics.begin(), report.diagnostics.end(), []( const diagnostic& d ) { return info( d.id ).breaks == impact::merge; } ) );
      validate_options strict;
      strict.strict = true;
      const auto strict_report = validate_file( log.string(), strict );
      EXPECT_EQ( strict_report.errors, report.warnings );
      EXPECT_EQ( strict_report.warnings, 0u );
      EXPECT_EQ( positions_and_codes( strict_report ), positions_and_codes( report ) );
   }
}

// Each hand-written sample is detected as the dialect it imitates (spec/format.md 5).
TEST( fixtures, hand_written_samples_are_detected_as_their_dialect )
{
   const std::map< std::string, dialect > samples = {
      { "ompl-0.9.0.log", dialect::ompl },
      { "ompl-0.10.log", dialect::ompl },
      { "ompl-0.14-progress.log", dialect::ompl },
      { "ompl-1.0.log", dialect::ompl },
      { "ompl-1.1-untyped-expprops.log", dialect::ompl },
      { "ompl-1.3-locale-fixed.log", dialect::ompl },
      { "ompl-1.5-runcount0.log", dialect::ompl },
      { "ompl-1.6-enum10.log", dialect::ompl },
      { "ompl-1.6-two-planners.log", dialect::ompl },
      { "ompl-2.0.log", dialect::ompl },
      { "moveit-legacy-l0.log", dialect::moveit_legacy_setup },
      { "moveit-legacy-l1.log", dialect::moveit_legacy },
      { "moveit-legacy-start.log", dialect::moveit_legacy_start },
      { "moveit1-0.9.log", dialect::moveit },
      { "moveit1-1.1.log", dialect::moveit },
      { "moveit2.log", dialect::moveit2 },
      { "robowflex-ra.log", dialect::robowflex },
      { "robowflex-rb.log", dialect::robowflex },
      { "moveit-benchmark-suite-2021.log", dialect::moveit_benchmark_suite },
   };
   for( const auto& [ name, expected ] : samples ) {
      SCOPED_TRACE( name );
      const auto report = validate_file( ( fixtures_dir() / "valid" / name ).string() );
      EXPECT_EQ( report.errors, 0u ) << joined( positions_and_codes( report ) );
      EXPECT_GT( report.planners, 0u );
      EXPECT_STREQ( to_string( report.detected ), to_string( expected ) );
   }
}

TEST( fixtures, forcing_a_dialect )
{
   validate_options options;
   options.force_dialect = dialect::ompl;
   // Read as plain OMPL, the repeated time/success of moveit_benchmark_suite are duplicates.
   const auto forced = validate_file( ( fixtures_dir() / "valid" / "moveit-benchmark-suite-2021.log" ).string(), options );
   EXPECT_EQ( forced.detected, dialect::ompl );
   EXPECT_EQ( forced.errors, 2u );
   const auto detected = validate_file( ( fixtures_dir() / "valid" / "moveit-benchmark-suite-2021.log" ).string() );
   EXPECT_EQ( detected.errors, 0u );
}

std::string to_crlf( const std::string& text )
{
   std::string out;
   for( const char c : text ) {
      if( c == '\n' ) {
         out += '\r';
      }
      out += c;
   }
   return out;
}

// CR LF line ends change nothing but W412 (spec/format.md 2.1): same lines, same columns.
TEST( fixtures, crlf_variants_give_the_same_diagnostics )
{
   std::vector< fs::path > logs = valid_fixtures();
   for( auto& l : invalid_fixtures() ) {
      logs.push_back( l );
   }
   for( auto& l : strict_fixtures() ) {
      logs.push_back( l );
   }
   std::size_t checked = 0;
   for( const auto& log : logs ) {
      const std::string text = slurp( log );
      if( text.find( '\r' ) != std::string::npos || text.find( '\n' ) == std::string::npos ) {
         continue;
      }
      SCOPED_TRACE( label( log ) );
      const auto lf = validate_string( text, "lf" );
      const auto crlf = validate_string( to_crlf( text ), "crlf" );
      auto expected = positions_and_codes( lf );
      const bool parsed = std::none_of( lf.diagnostics.begin(), lf.diagnostics.end(), []( const diagnostic& d ) { return std::string( code_text( d.id ) ).rfind( "E1", 0 ) == 0 || d.id == code::empty_input; } );
      if( parsed ) {
         expected.push_back( "1:1 W412" );
      }
      auto actual = positions_and_codes( crlf );
      std::sort( expected.begin(), expected.end() );
      std::sort( actual.begin(), actual.end() );
      EXPECT_EQ( joined( actual ), joined( expected ) );
      EXPECT_EQ( crlf.errors, lf.errors );
      ++checked;
   }
   EXPECT_GE( checked, 80u );
}

// A valid log cut anywhere before its end (except in trailing blank lines) is an error:
// every line boundary, and the middle of every line.
TEST( fixtures, every_truncation_of_a_valid_log_is_an_error )
{
   for( const auto& log : valid_fixtures() ) {
      const std::string text = slurp( log );
      if( text.size() > 20000 ) {
         continue;
      }
      SCOPED_TRACE( label( log ) );
      std::vector< std::size_t > cuts;
      for( std::size_t start = 0; start < text.size(); ) {
         const std::size_t lf = text.find( '\n', start );
         const std::size_t end = lf == std::string::npos ? text.size() : lf + 1;
         cuts.push_back( start + ( end - start ) / 2 );   // inside the line
         cuts.push_back( end );                           // after it
         start = end;
      }
      for( const std::size_t cut : cuts ) {
         const std::string_view rest = std::string_view( text ).substr( cut );
         if( rest.find_first_not_of( "\r\n" ) == std::string_view::npos ) {
            continue;   // only line ends were cut away
         }
         const auto report = validate_string( text.substr( 0, cut ), "cut" );
         EXPECT_GT( report.errors, 0u ) << "the first " << cut << " bytes of " << label( log ) << " were accepted";
      }
   }
}

// Every code of the catalogue is shown by some fixture (or, for E001 and E117, by
// the tests that need a missing file or lowered limits).
TEST( fixtures, every_code_is_exercised )
{
   std::set< std::string > seen = { "E001", "E117" };
   std::vector< fs::path > logs = valid_fixtures();
   for( auto& l : invalid_fixtures() ) {
      logs.push_back( l );
   }
   for( auto& l : strict_fixtures() ) {
      logs.push_back( l );
   }
   for( const auto& log : logs ) {
      if( const auto e = read_expected( log ) ) {
         for( const auto& d : e->diagnostics ) {
            seen.insert( d.substr( d.find( ' ' ) + 1 ) );
         }
      }
   }
   for( const auto& c : catalogue() ) {
      EXPECT_TRUE( seen.count( c.text ) ) << c.text << " (" << c.summary << ") is in no fixture's .expected";
   }
}

// The limits against hostile input (limits.hpp; spec/format.md 8): exceeding one is
// E117 at the line that does, never a crash.
TEST( fixtures, limits )
{
   const std::string base = slurp( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" );
   const auto with = []( auto change ) {
      validate_options o;
      change( o.max );
      return o;
   };
   struct limit_case {
      const char* what;
      validate_options options;
      std::string where;   // LINE of the E117
   };
   const std::vector< limit_case > cases = {
      { "planners", with( []( limits& m ) { m.max_planners = 1; } ), "37" },
      { "line length", with( []( limits& m ) { m.max_line_length = 30; } ), "34" },
      { "run properties", with( []( limits& m ) { m.max_properties = 5; } ), "32" },
      { "runs", with( []( limits& m ) { m.max_runs = 1; } ), "35" },
      { "experiment properties", with( []( limits& m ) { m.max_experiment_properties = 1; } ), "5" },
      { "enum values", with( []( limits& m ) { m.max_enum_values = 5; } ), "21" },
      { "progress samples", with( []( limits& m ) { m.max_progress_samples = 2; } ), "54" },
   };
   for( const auto& c : cases ) {
      SCOPED_TRACE( c.what );
      const auto report = validate_string( base, "base", c.options );
      ASSERT_FALSE( report.diagnostics.empty() );
      const auto* e = report.first_error();
      ASSERT_NE( e, nullptr );
      EXPECT_EQ( std::string( code_text( e->id ) ), "E117" );
      EXPECT_EQ( std::to_string( e->pos.line ), c.where );
   }
   validate_options small;
   small.max.max_input_size = 100;
   const auto too_big = validate_string( base, "base", small );
   ASSERT_EQ( too_big.diagnostics.size(), 1u );
   EXPECT_EQ( too_big.diagnostics[ 0 ].id, code::io_error );
   // The defaults accept the fixtures (checked above) and are the documented ones.
   const limits defaults;
   EXPECT_EQ( defaults.max_properties, 1900u );
   EXPECT_EQ( defaults.max_experiment_properties, 1900u );
}

// A missing "|>>>" is reported at once, however much text follows (the reference
// reader loops forever on it).
TEST( fixtures, an_unclosed_block_never_hangs )
{
   std::string log = "OMPL version 1.6.0\nExperiment x\nRunning on h\nStarting at 2026-01-01 00:00:00\n<<<|\n";
   for( int i = 0; i < 200000; ++i ) {
      log += "setup text without an end, line " + std::to_string( i ) + "\n";
   }
   const auto start = std::chrono::steady_clock::now();
   const auto report = validate_string( log, "unclosed" );
   const auto seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
   EXPECT_LT( seconds, 5.0 );
   ASSERT_EQ( report.diagnostics.size(), 1u );
   EXPECT_EQ( report.diagnostics[ 0 ].id, code::unterminated_block );
   EXPECT_EQ( report.diagnostics[ 0 ].pos.line, 5u );
   EXPECT_EQ( report.diagnostics[ 0 ].pos.column, 1u );
}

// A planner whose runs are in two blocks (an export of a database whose runs of two
// planners interleave) is one planner: E218 is for a name repeated with other parameters.
TEST( fixtures, one_planner_in_two_blocks_is_not_a_duplicate )
{
   std::istringstream lines( slurp( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ) );
   std::vector< std::string > kept;
   for( std::string line; std::getline( lines, line ); ) {
      kept.push_back( line );
   }
   ASSERT_GE( kept.size(), 56u );
   // Lines 37-56 (the second planner) become a copy of lines 23-36 (the first).
   std::string text;
   for( std::size_t k = 0; k < 36; ++k ) {
      text += kept[ k ] + "\n";
   }
   for( std::size_t k = 22; k < 36; ++k ) {
      text += kept[ k ] + "\n";
   }
   const auto split = validate_string( text, "split" );
   EXPECT_EQ( split.errors, 0u ) << joined( positions_and_codes( split ) );
   // The same name with another parameter value is two planners.
   const std::string other = text.substr( 0, text.rfind( "range = 0" ) ) + "range = 0.5" + text.substr( text.rfind( "range = 0" ) + 9 );
   const auto twice = validate_string( other, "twice" );
   ASSERT_EQ( twice.errors, 1u ) << joined( positions_and_codes( twice ) );
   EXPECT_EQ( twice.diagnostics.front().id, code::duplicate_planner );
}

// A long source line is shown as the 200 characters around the caret (spec/errors.md, "Output").
TEST( fixtures, long_source_lines_are_cut_around_the_caret )
{
   diagnostic d;
   d.file = "long.log";
   d.pos = position{ 3, 4001, 0 };
   d.source_line = std::string( 4000, 'x' ) + "BAD" + std::string( 20, '\0' ) + std::string( 3000, 'y' );
   const std::string text = format_text( d );
   std::istringstream lines( text );
   std::string head, shown, caret;
   std::getline( lines, head );
   std::getline( lines, shown );
   std::getline( lines, caret );
   EXPECT_LE( shown.size(), 210u ) << shown;
   EXPECT_EQ( shown.substr( 0, 4 ), "... " );
   EXPECT_EQ( shown.substr( shown.size() - 4 ), " ..." );
   ASSERT_EQ( caret.size(), caret.find( '^' ) + 1 );
   EXPECT_EQ( shown.substr( caret.size() - 1, 3 ), "BAD" ) << shown << "\n" << caret;
   EXPECT_NE( shown.find( "\\x00" ), std::string::npos ) << "control bytes escaped";
}

TEST( fixtures, degenerate_inputs )
{
   EXPECT_EQ( validate_string( "", "empty" ).diagnostics.at( 0 ).id, code::empty_input );
   EXPECT_EQ( validate_string( "\n", "newline" ).diagnostics.at( 0 ).id, code::expected_experiment );
   EXPECT_EQ( validate_string( std::string( 1000, '\0' ), "nul" ).diagnostics.at( 0 ).id, code::binary_input );
   // One stray NUL in a log is not binary data (E217 says where it is).
   EXPECT_NE( validate_string( "Experiment x\nRunning on host\nStarting at 2026-12-22 08:00:00\n" + std::string( 1, '\0' ) + "\n", "one nul" ).diagnostics.at( 0 ).id, code::binary_input );
   EXPECT_EQ( validate_string( "Experiment", "one word" ).diagnostics.at( 0 ).id, code::expected_hostname );
   EXPECT_EQ( validate_string( "\xef\xbb\xbf" "Experiment x\n", "bom" ).diagnostics.at( 0 ).id, code::expected_experiment );
}

}  // namespace
}  // namespace benchlog::test
