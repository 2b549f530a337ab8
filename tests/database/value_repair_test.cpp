// The value repair of spec/database.md ("Deliberate fixes"): one rule, benchlog::read_stored_text
// (benchlog/value.hpp), for what merge stores, what migrate's step 4 repairs and how report,
// compare and serve read a stored text; and merge's per-cell fast path (storage's map_cell)
// agreeing with it for every numeric type.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "benchlog/value.hpp"
#include "value_rules.hpp"

namespace {

using benchlog::read_stored_text;
using benchlog::stored_text;
using benchlog::value_kind;
using tag = stored_text::tag;

struct row {
   const char* text;
   value_kind kind;
   tag expected;
   double number = 0;
};

TEST( value_repair, one_rule_for_a_stored_text )
{
   const std::vector< row > rows = {
      { "", value_kind::real, tag::null },
      { "nan", value_kind::real, tag::nonfinite },
      { "-nan", value_kind::integer, tag::nonfinite },
      { "NaN", value_kind::boolean, tag::nonfinite },   // NULL in a BOOLEAN column too (migrate kept it as text)
      { "Infinity", value_kind::enum_index, tag::nonfinite },
      { "-inf", value_kind::unknown, tag::nonfinite },
      { "true", value_kind::boolean, tag::boolean_word, 1 },
      { "false", value_kind::boolean, tag::boolean_word, 0 },
      { "false", value_kind::unknown, tag::boolean_word, 0 },
      { "TRUE", value_kind::boolean, tag::text },   // a log's E303: not a word MoveIt writes
      { "True", value_kind::unknown, tag::text },
      { "true", value_kind::real, tag::text },
      { "true", value_kind::text, tag::text },
      { "1", value_kind::boolean, tag::number, 1 },
      { "10,3398", value_kind::real, tag::comma_decimal, 10.3398 },
      { "10,3398", value_kind::unknown, tag::comma_decimal, 10.3398 },
      { "10,3398", value_kind::integer, tag::text },
      { "1.5", value_kind::real, tag::number, 1.5 },
      { "-3", value_kind::integer, tag::number, -3 },
      { "1e-3", value_kind::unknown, tag::number, 1e-3 },
      { " 1", value_kind::real, tag::text },   // blanks are not trimmed (SQLite's affinity has converted padded numbers)
      { "1 ", value_kind::unknown, tag::text },
      { "\t1", value_kind::unknown, tag::text },
      { "1 s", value_kind::real, tag::text },
      { "0x10", value_kind::unknown, tag::text },
      { "nan", value_kind::text, tag::text },
   };
   for( const auto& r : rows ) {
      const stored_text v = read_stored_text( r.text, r.kind );
      EXPECT_EQ( int( v.t ), int( r.expected ) ) << "'" << r.text << "' as kind " << int( r.kind );
      if( v.t == r.expected && ( r.expected == tag::number || r.expected == tag::comma_decimal || r.expected == tag::boolean_word ) ) {
         EXPECT_DOUBLE_EQ( v.number, r.number ) << r.text;
      }
   }
}

// merge binds a cell as NULL, 1/0, a rewritten comma decimal or text (for SQLite's
// affinity to convert): the same classes as read_stored_text for every numeric type.
TEST( value_repair, merge_stores_what_the_rule_says )
{
   namespace d = benchlog::storage::detail;
   const char* texts[] = { "", "nan", "inf", "-nan", "NaN", "+inf", "-Infinity", "INF", "true", "false", "TRUE", "True", "FALSE", "0", "1", "-1", "2", "1.5",
                           "-0.25", ".5", "1e-3", "10,3398", "-0,5", "1,2,3", " 1", "1 ", "\t1", "1 s", "abc", "0x10", "truex" };
   const struct {
      const char* type;
      value_kind kind;
   } types[] = { { "BOOLEAN", value_kind::boolean }, { "INTEGER", value_kind::integer }, { "REAL", value_kind::real }, { "DOUBLE", value_kind::real }, { "ENUM", value_kind::enum_index } };
   for( const auto& t : types ) {
      const d::rule r = d::rule_of( t.type );
      for( const char* text : texts ) {
         const d::mapped m = d::map_cell( text, r );
         const stored_text v = read_stored_text( text, t.kind );
         const std::string where = std::string( "'" ) + text + "' in " + t.type;
         switch( v.t ) {
            case tag::null:
            case tag::nonfinite:
               EXPECT_EQ( int( m.k ), int( d::cell::kind::null ) ) << where;
               break;
            case tag::boolean_word:
               EXPECT_EQ( int( m.k ), int( v.number != 0 ? d::cell::kind::one : d::cell::kind::zero ) ) << where;
               break;
            case tag::comma_decimal:
               EXPECT_EQ( int( m.k ), int( d::cell::kind::text ) ) << where;
               EXPECT_TRUE( m.rewritten ) << where;
               break;
            case tag::number:
            case tag::text:
               // An integer handed over as one, or text that the column's affinity converts.
               EXPECT_TRUE( m.k == d::cell::kind::integer || m.k == d::cell::kind::text ) << where;
               EXPECT_FALSE( m.rewritten ) << where;
               break;
         }
      }
   }
}

}  // namespace
