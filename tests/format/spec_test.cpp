// The spec documents against the code, so that they cannot drift: spec/errors.md
// lists exactly the catalogue's codes with their severity and impact, spec/format.md
// has every rule of grammar.hpp and names only codes that exist, and
// fixtures/README.md says how every fixture of this suite was made.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>

#include "benchlog/diagnostic.hpp"
#include "format_support.hpp"

namespace benchlog::test {
namespace {

const char* impact_words( impact i )
{
   switch( i ) {
      case impact::invalid:
         return "invalid";
      case impact::merge:
         return "merge";
      case impact::planner_arena:
         return "planner arena";
      case impact::reference:
         return "reference";
      case impact::style:
         break;
   }
   return "style";
}

struct documented {
   std::string severity;
   std::string impact;
   std::size_t order = 0;
};

// "### E101 expected experiment" headings, each followed by "**Severity**: X · **Impact**: Y".
std::map< std::string, documented > errors_md_codes()
{
   const std::string text = slurp( source_dir() / "spec" / "errors.md" );
   std::map< std::string, documented > out;
   const std::regex heading( R"(^### ([A-Z]\d{3})\b[^\n]*\n+\*\*Severity\*\*: ([a-z ]+) · \*\*Impact\*\*: ([a-z ]+?)( ·|\n))", std::regex::multiline );
   std::size_t order = 0;
   for( auto it = std::sregex_iterator( text.begin(), text.end(), heading ); it != std::sregex_iterator(); ++it ) {
      EXPECT_TRUE( out.emplace( ( *it )[ 1 ], documented{ ( *it )[ 2 ], ( *it )[ 3 ], order++ } ).second ) << ( *it )[ 1 ] << " is documented twice";
   }
   // Every "### X999" heading has the severity line (none escapes the regex above).
   const std::regex any_heading( R"(^### ([A-Z]\d{3})\b)", std::regex::multiline );
   std::size_t headings = 0;
   for( auto it = std::sregex_iterator( text.begin(), text.end(), any_heading ); it != std::sregex_iterator(); ++it ) {
      ++headings;
      EXPECT_TRUE( out.count( ( *it )[ 1 ] ) ) << ( *it )[ 1 ] << ": heading without '**Severity**: ... · **Impact**: ...'";
   }
   EXPECT_EQ( headings, out.size() );
   return out;
}

TEST( spec, errors_md_lists_exactly_the_catalogue )
{
   const auto doc = errors_md_codes();
   std::size_t k = 0;
   for( const auto& c : catalogue() ) {
      SCOPED_TRACE( c.text );
      const auto it = doc.find( c.text );
      if( it == doc.end() ) {
         ADD_FAILURE() << c.text << " (" << c.summary << ") is not documented in spec/errors.md";
         continue;
      }
      EXPECT_EQ( it->second.severity, severity_name( c.level ) );
      EXPECT_EQ( it->second.impact, impact_words( c.breaks ) );
      EXPECT_EQ( it->second.order, k ) << "spec/errors.md lists the codes in the catalogue's order";
      EXPECT_EQ( c.text[ 0 ], c.level == severity::error ? 'E' : 'W' );
      ++k;
   }
   std::set< std::string > codes;
   for( const auto& c : catalogue() ) {
      EXPECT_TRUE( codes.insert( c.text ).second ) << c.text << " twice in the catalogue";
   }
   for( const auto& [ code, d ] : doc ) {
      EXPECT_TRUE( codes.count( code ) ) << code << " is documented but not in the catalogue";
   }
}

// Every rule of grammar.hpp is a production "name ::=" of spec/format.md.
TEST( spec, format_md_has_every_grammar_rule )
{
   const std::string header = slurp( source_dir() / "libformat" / "src" / "grammar.hpp" );
   const std::string spec = slurp( source_dir() / "spec" / "format.md" );
   const std::regex rule_re( R"(^struct ([a-z_]+)( :|$))", std::regex::multiline );
   std::size_t rules = 0;
   for( auto it = std::sregex_iterator( header.begin(), header.end(), rule_re ); it != std::sregex_iterator(); ++it ) {
      const std::string rule = ( *it )[ 1 ];
      if( rule == "error" ) {
         continue;
      }
      ++rules;
      const std::regex production( "(^|\\n)" + rule + " +::=" );
      EXPECT_TRUE( std::regex_search( spec, production ) ) << "spec/format.md has no production '" << rule << " ::='";
   }
   EXPECT_GT( rules, 50u );
}

// The codes spec/format.md names exist.
TEST( spec, format_md_names_existing_codes )
{
   const std::string spec = slurp( source_dir() / "spec" / "format.md" );
   std::set< std::string > codes;
   for( const auto& c : catalogue() ) {
      codes.insert( c.text );
   }
   const std::regex code_re( R"(\b([EW]\d{3})\b)" );
   std::size_t named = 0;
   for( auto it = std::sregex_iterator( spec.begin(), spec.end(), code_re ); it != std::sregex_iterator(); ++it ) {
      ++named;
      EXPECT_TRUE( codes.count( ( *it )[ 1 ] ) ) << ( *it )[ 1 ] << " is named in spec/format.md but is no code";
   }
   EXPECT_GT( named, 50u );
}

// fixtures/README.md says how every fixture with expected diagnostics was made.
TEST( spec, fixtures_readme_lists_every_fixture )
{
   const std::string readme = slurp( fixtures_dir() / "README.md" );
   std::vector< fs::path > logs = valid_fixtures();
   for( auto& l : invalid_fixtures() ) {
      logs.push_back( l );
   }
   for( auto& l : strict_fixtures() ) {
      logs.push_back( l );
   }
   for( const auto& log : logs ) {
      if( !read_expected( log ) ) {
         continue;
      }
      const std::string relative = fs::relative( log, fixtures_dir() ).string();
      EXPECT_NE( readme.find( "`" + relative + "`" ), std::string::npos ) << relative << " is not in fixtures/README.md";
   }
}

}  // namespace
}  // namespace benchlog::test
