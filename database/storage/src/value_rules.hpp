// How the reference's value conventions and the fixes map a log's text to the
// database (spec/database.md, "Values" and "Conventions"): per column type, a
// rule; per cell, NULL, 0/1, an integer or text.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "benchlog/ascii.hpp"
#include "benchlog/model.hpp"
#include "benchlog/value.hpp"
#include "messages.hpp"

namespace benchlog::storage::detail {

// How the cells of a column are stored (spec/database.md, "Values").
enum class rule : std::uint8_t {
   text,      // '', nan, inf -> NULL (the reference), anything else as text
   numeric,   // also every other non-finite spelling -> NULL (fix)
   integer,   // numeric; canonical integers are handed over as integers too
   boolean,   // integer; also true/false -> 1/0 (fix)
   real,      // numeric; also comma decimals -> '.' decimals (fix)
};

rule rule_of( std::string_view type_word );

struct mapped {
   cell::kind k;
   std::string_view text;
   bool rewritten = false;   // text is a comma decimal with the comma to be replaced
   std::int64_t i = 0;
};

// The cell mapping runs once per cell of every run: it is inline here so that the
// reader's row loop does not pay a call per cell.

// nan, inf, infinity in any case, with an optional sign.
inline bool nonfinite_word( std::string_view t ) noexcept
{
   if( !t.empty() && ( t.front() == '+' || t.front() == '-' ) ) {
      t.remove_prefix( 1 );
   }
   return iequals( t, "nan" ) || iequals( t, "inf" ) || iequals( t, "infinity" );
}

inline bool is_digit( char c ) noexcept
{
   return c >= '0' && c <= '9';
}

// The reference stores NULL for exactly these; everything else is bound as text.
inline bool reference_null( std::string_view t ) noexcept
{
   return t.empty() || t == "nan" || t == "inf";
}

// "0" or [-][1-9][0-9]* with at most 18 digits: the text SQLite would turn into
// exactly this integer, and that it writes back for it.
inline bool canonical_integer( std::string_view t, std::int64_t& out ) noexcept
{
   const bool negative = !t.empty() && t.front() == '-';
   const std::string_view digits = negative ? t.substr( 1 ) : t;
   if( digits.empty() || digits.size() > 18 || ( digits.front() == '0' && ( digits.size() > 1 || negative ) ) ) {
      return false;
   }
   std::int64_t v = 0;
   for( const char c : digits ) {
      if( !is_digit( c ) ) {
         return false;
      }
      v = v * 10 + ( c - '0' );
   }
   out = negative ? -v : v;
   return true;
}

inline mapped map_cell( std::string_view t, rule r ) noexcept
{
   if( reference_null( t ) ) {
      return { cell::kind::null, {} };
   }
   const char c = t.front();
   const bool starts_like_number = is_digit( c ) || ( ( c == '-' || c == '+' || c == '.' ) && t.size() > 1 && ( is_digit( t[ 1 ] ) || t[ 1 ] == '.' ) );
   if( r == rule::text ) {
      return { cell::kind::text, t };
   }
   if( starts_like_number ) {
      std::int64_t i = 0;
      if( ( r == rule::integer || r == rule::boolean ) && canonical_integer( t, i ) ) {
         return { cell::kind::integer, t, false, i };
      }
      if( r == rule::real && std::memchr( t.data(), ',', t.size() ) != nullptr && interpret( t, value_kind::real ).comma_decimal ) {
         return { cell::kind::text, t, true };
      }
      return { cell::kind::text, t };
   }
   if( nonfinite_word( t ) ) {
      return { cell::kind::null, {} };
   }
   if( r == rule::boolean ) {
      if( t == "true" ) {
         return { cell::kind::one, {} };
      }
      if( t == "false" ) {
         return { cell::kind::zero, {} };
      }
   }
   return { cell::kind::text, t };
}

// The same for a single value (experiment properties).
value map_value( std::string_view t, rule r, bool empty_is_text );

// A number of the header (float() in the reference); comma decimals are read too.
value header_number( const std::string& token );

// Columns of a planner's properties; a property listed twice (moveit_benchmark_suite
// repeats 'time' and 'success') keeps its first cell: `keep` says where each
// property's cell goes (-1: dropped), `rules` how each is mapped.
void columns_of( const std::vector< property_decl >& properties, std::vector< column_spec >& columns, std::vector< int >& keep, std::vector< rule >& rules );

}  // namespace benchlog::storage::detail
