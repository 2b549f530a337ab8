// The grammar of libformat/src/grammar.hpp as a whole (spec/format.md, section 2):
// PEGTL's grammar analysis, one test per rule (grammar_tokens_test.cpp,
// grammar_preamble_test.cpp, grammar_planner_test.cpp), and the error messages of
// the rules that must match.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze.hpp>

#include "benchlog/diagnostic.hpp"
#include "format_support.hpp"
#include "grammar_support.hpp"

namespace {

using namespace benchlog::test;

// ---------------------------------------------------------------- the grammar as a whole

// PEGTL's analysis finds rules that could loop without consuming input.
TEST( grammar, analysis_finds_no_problem )
{
   EXPECT_EQ( pegtl::analyze< g::logfile >( 1 ), 0u );
}

// Every rule of grammar.hpp has its test (named after the rule).
TEST( grammar, every_rule_is_tested )
{
   const std::string header = benchlog::test::slurp( benchlog::test::source_dir() / "libformat" / "src" / "grammar.hpp" );
   std::set< std::string > rules;
   const std::regex rule_re( R"(^struct ([a-z_]+)( :|$))", std::regex::multiline );
   for( auto it = std::sregex_iterator( header.begin(), header.end(), rule_re ); it != std::sregex_iterator(); ++it ) {
      if( ( *it )[ 1 ] != "error" ) {
         rules.insert( ( *it )[ 1 ] );
      }
   }
   ASSERT_GT( rules.size(), 50u );
   std::set< std::string > tested;
   const auto* unit = ::testing::UnitTest::GetInstance();
   for( int s = 0; s < unit->total_test_suite_count(); ++s ) {
      const auto* suite = unit->GetTestSuite( s );
      if( std::string( suite->name() ) == "grammar_rule" ) {
         for( int t = 0; t < suite->total_test_count(); ++t ) {
            tested.insert( suite->GetTestInfo( t )->name() );
         }
      }
   }
   for( const auto& r : rules ) {
      EXPECT_TRUE( tested.count( r ) ) << "rule '" << r << "' of grammar.hpp has no TEST( grammar_rule, " << r << " )";
   }
   for( const auto& t : tested ) {
      EXPECT_TRUE( rules.count( t ) ) << "TEST( grammar_rule, " << t << " ) names no rule of grammar.hpp";
   }
}

// The rules that must match carry a message that starts with an error code of the catalogue.
template< typename Rule >
void expect_message_code( const char* rule )
{
   const char* message = g::error_message< Rule >;
   ASSERT_NE( message, nullptr ) << rule;
   const std::string m( message );
   const std::string code = m.substr( 0, m.find( ' ' ) );
   bool found = false;
   for( const auto& c : benchlog::catalogue() ) {
      if( code == c.text ) {
         found = true;
         EXPECT_EQ( c.level, benchlog::severity::error ) << rule;
      }
   }
   EXPECT_TRUE( found ) << rule << ": " << m;
}

TEST( grammar, messages_carry_catalogue_codes )
{
#define MESSAGE( R ) expect_message_code< g::R >( #R )
   MESSAGE( experiment );
   MESSAGE( hostname );
   MESSAGE( date );
   MESSAGE( block_body );
   MESSAGE( block_open_end );
   MESSAGE( time_limit );
   MESSAGE( total_time );
   MESSAGE( num_planners );
   MESSAGE( num_common_properties );
   MESSAGE( planner_property );
   MESSAGE( num_run_properties );
   MESSAGE( num_run_measurements );
   MESSAGE( planner_end );
   MESSAGE( num_progress_runs );
   MESSAGE( exp_property );
   MESSAGE( enum_ );
   MESSAGE( end_of_log );
#undef MESSAGE
   // Every rule used under must<> has a message: the grammar raises no PEGTL-internal text.
   const std::string header = benchlog::test::slurp( benchlog::test::source_dir() / "libformat" / "src" / "grammar.hpp" );
   const std::regex must_re( R"(must< ([a-z_]+) >)" );
   for( auto it = std::sregex_iterator( header.begin(), header.end(), must_re ); it != std::sregex_iterator(); ++it ) {
      const std::string rule = ( *it )[ 1 ];
      EXPECT_NE( header.find( "error_message< " + rule + " >" ), std::string::npos ) << "must< " << rule << " > has no error_message";
   }
}

}  // namespace
