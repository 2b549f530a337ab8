// The lexical rules of libformat/src/grammar.hpp (spec/format.md, section 2): the
// hand-written rules, tokens and lines; one test per rule, named after it, in the
// order of grammar.hpp (grammar_test.cpp checks that every rule has its test).
#include <gtest/gtest.h>

#include "grammar_support.hpp"

namespace {

using namespace benchlog::test;

// ---------------------------------------------------------------- hand-written rules

TEST( grammar_rule, line_text )
{
   ACCEPTS( line_text, "" );
   ACCEPTS( line_text, "a b; c" );
   ACCEPTS( line_text, "ends with CR\r" );   // a lone CR is text
   REJECTS( line_text, "abc\n" );            // stops before the LF
   REJECTS( line_text, "abc\r\n" );          // and before the CR of CRLF
   CONSUMES( line_text, "abc\r\nx", 3 );
   CONSUMES( line_text, "a\rb\n", 3 );
}

TEST( grammar_rule, full_line )
{
   ACCEPTS( full_line, "abc\n" );
   ACCEPTS( full_line, "abc" );   // the last line may lack its newline
   ACCEPTS( full_line, "\n" );
   ACCEPTS( full_line, "abc\r\n" );
   REJECTS( full_line, "" );      // consumes at least one byte, so it can repeat
   CONSUMES( full_line, "a\nb\n", 2 );
}

TEST( grammar_rule, block_text )
{
   CONSUMES( block_text, "text\n|>>>\n", 5 );
   CONSUMES( block_text, "|>>>\n", 0 );                 // an empty block (robowflex R-b)
   CONSUMES( block_text, "text|>>>\n", 4 );             // text without its final newline (W402)
   CONSUMES( block_text, "a|>>>b\n|>>>", 7 );           // "|>>>" ends the block only at a line end
   CONSUMES( block_text, "a\r\n|>>>\r\n", 3 );
   CONSUMES( block_text, "text\n", -1 );                // never closed
   CONSUMES( block_text, "text\n|>>> \n", -1 );
}

// ---------------------------------------------------------------- tokens and lines

TEST( grammar_rule, sp )
{
   ACCEPTS( sp, " " );
   REJECTS( sp, "" );
   REJECTS( sp, "  " );
   REJECTS( sp, "\t" );
}

TEST( grammar_rule, token )
{
   ACCEPTS( token, "23" );
   ACCEPTS( token, "-1" );
   ACCEPTS( token, "1.5e+308" );
   ACCEPTS( token, "abc;" );   // numbers are the validator's business
   REJECTS( token, "" );
   REJECTS( token, "1 2" );
   REJECTS( token, "1\t" );
   REJECTS( token, "1\n" );
}

TEST( grammar_rule, nonempty_text )
{
   ACCEPTS( nonempty_text, "a" );
   ACCEPTS( nonempty_text, "a b" );
   REJECTS( nonempty_text, "" );
   REJECTS( nonempty_text, "\n" );
   REJECTS( nonempty_text, "\r\n" );
}

TEST( grammar_rule, blank_line )
{
   ACCEPTS( blank_line, "\n" );
   ACCEPTS( blank_line, "\r\n" );
   REJECTS( blank_line, "" );
   REJECTS( blank_line, " \n" );
}

}  // namespace
