// Helpers of the grammar tests (grammar_*_test.cpp): a rule's result on a text,
// the bytes it consumes, the code of the error it raises, and a small log.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <string_view>

#include <tao/pegtl.hpp>

#include "grammar.hpp"

namespace benchlog::test {

namespace pegtl = tao::pegtl;
namespace g = benchlog::grammar;

enum class result { accept, reject, raise };

inline std::ostream& operator<<( std::ostream& o, result r )
{
   return o << ( r == result::accept ? "accept" : ( r == result::reject ? "reject" : "raise" ) );
}

inline std::string shown( std::string_view text )
{
   std::string out = "\"";
   for( const char c : text ) {
      if( c == '\n' ) {
         out += "\\n";
      }
      else if( c == '\r' ) {
         out += "\\r";
      }
      else {
         out += c;
      }
   }
   return out + "\"";
}

// The whole text matches the rule: parse< seq< Rule, eof > >.
template< typename Rule >
inline result whole( std::string_view text )
{
   pegtl::memory_input<> in( text.data(), text.size(), "test" );
   try {
      return pegtl::parse< pegtl::seq< Rule, pegtl::eof > >( in ) ? result::accept : result::reject;
   }
   catch( const pegtl::parse_error& ) {
      return result::raise;
   }
}

// How many bytes the rule consumes from the start of the text (-1: no match, -2: raised).
template< typename Rule >
inline long consumed( std::string_view text )
{
   pegtl::memory_input<> in( text.data(), text.size(), "test" );
   try {
      if( !pegtl::parse< Rule >( in ) ) {
         return -1;
      }
      return long( in.current() - in.begin() );
   }
   catch( const pegtl::parse_error& ) {
      return -2;
   }
}

// The code of the error raised with the project's control (messages start with it).
template< typename Rule >
inline std::string raised_code( std::string_view text )
{
   pegtl::memory_input<> in( text.data(), text.size(), "test" );
   try {
      pegtl::parse< Rule, pegtl::nothing, g::control >( in );
   }
   catch( const pegtl::parse_error& e ) {
      const std::string m( e.message() );
      return m.substr( 0, m.find( ' ' ) );
   }
   return "";
}

// A small but complete OMPL log, and its parts.
inline const std::string preamble_text =
   "OMPL version 1.6.0\n"
   "Experiment wall2d\n"
   "1 experiment properties\n"
   "wall height REAL = 0.9\n"
   "Running on vm\n"
   "Starting at 2026-12-13 00:38:20\n"
   "<<<|\nsetup text\n|>>>\n"
   "<<<|\ncpu text\n|>>>\n"
   "11020494337265885 is the random seed\n"
   "0.1 seconds per run\n"
   "1000 MB per run\n"
   "1 runs per planner\n"
   "1.36984 seconds spent to collect the data\n"
   "1 enum type\n"
   "status|Unknown status|Timeout\n"
   "1 planners\n";
inline const std::string progress_text =
   "2 progress properties for each run\n"
   "best cost REAL\n"
   "time REAL\n"
   "1 runs\n"
   "1.9,0.05,;1.8,0.1,;\n";
inline const std::string planner_text =
   "geometric_RRTstar\n"
   "1 common properties\n"
   "range = 0.28\n"
   "2 properties for each run\n"
   "solved BOOLEAN\n"
   "time REAL\n"
   "1 runs\n"
   "1; 0.1; \n" +
   progress_text + ".\n";

}  // namespace benchlog::test

// A rule on a whole text, or the bytes it consumes; the message names rule and text.
#define ACCEPTS( R, text ) EXPECT_EQ( ::benchlog::test::whole< ::benchlog::grammar::R >( text ), ::benchlog::test::result::accept ) << #R << " on " << ::benchlog::test::shown( text )
#define REJECTS( R, text ) EXPECT_EQ( ::benchlog::test::whole< ::benchlog::grammar::R >( text ), ::benchlog::test::result::reject ) << #R << " on " << ::benchlog::test::shown( text )
#define RAISES( R, text ) EXPECT_EQ( ::benchlog::test::whole< ::benchlog::grammar::R >( text ), ::benchlog::test::result::raise ) << #R << " on " << ::benchlog::test::shown( text )
#define CONSUMES( R, text, n ) EXPECT_EQ( ::benchlog::test::consumed< ::benchlog::grammar::R >( text ), long( n ) ) << #R << " on " << ::benchlog::test::shown( text )
