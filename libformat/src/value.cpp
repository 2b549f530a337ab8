#include "benchlog/value.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include "benchlog/ascii.hpp"

namespace benchlog {

namespace {

bool is_digit( char c ) noexcept
{
   return c >= '0' && c <= '9';
}

// VARCHAR(n), any case.
bool is_varchar( std::string_view t ) noexcept
{
   if( t.size() < 10 || !iequals( t.substr( 0, 8 ), "VARCHAR(" ) || t.back() != ')' ) {
      return false;
   }
   for( char c : t.substr( 8, t.size() - 9 ) ) {
      if( !is_digit( c ) ) {
         return false;
      }
   }
   return true;
}

enum class nonfinite { none, nan, pos_inf, neg_inf };

nonfinite nonfinite_of( std::string_view t ) noexcept
{
   std::string_view body = t;
   bool negative = false;
   if( !body.empty() && ( body.front() == '-' || body.front() == '+' ) ) {
      negative = body.front() == '-';
      body.remove_prefix( 1 );
   }
   if( iequals( body, "NAN" ) ) {
      return nonfinite::nan;
   }
   if( iequals( body, "INF" ) || iequals( body, "INFINITY" ) ) {
      return negative ? nonfinite::neg_inf : nonfinite::pos_inf;
   }
   return nonfinite::none;
}

// [+-]? (digits [. digits*] | . digits) ([eE] [+-]? digits)?
bool is_decimal( std::string_view t, char point ) noexcept
{
   std::size_t i = 0;
   const std::size_t n = t.size();
   if( i < n && ( t[ i ] == '+' || t[ i ] == '-' ) ) {
      ++i;
   }
   std::size_t digits = 0;
   while( i < n && is_digit( t[ i ] ) ) {
      ++i;
      ++digits;
   }
   if( i < n && t[ i ] == point ) {
      ++i;
      while( i < n && is_digit( t[ i ] ) ) {
         ++i;
         ++digits;
      }
   }
   if( digits == 0 ) {
      return false;
   }
   if( i < n && ( t[ i ] == 'e' || t[ i ] == 'E' ) ) {
      ++i;
      if( i < n && ( t[ i ] == '+' || t[ i ] == '-' ) ) {
         ++i;
      }
      std::size_t exponent = 0;
      while( i < n && is_digit( t[ i ] ) ) {
         ++i;
         ++exponent;
      }
      if( exponent == 0 ) {
         return false;
      }
   }
   return i == n;
}

}  // namespace

value_kind kind_of_type( std::string_view t ) noexcept
{
   if( iequals( t, "BOOLEAN" ) ) {
      return value_kind::boolean;
   }
   if( iequals( t, "INTEGER" ) || iequals( t, "INT" ) || iequals( t, "BIGINT" ) ) {
      return value_kind::integer;
   }
   if( iequals( t, "REAL" ) || iequals( t, "DOUBLE" ) ) {
      return value_kind::real;
   }
   if( iequals( t, "ENUM" ) ) {
      return value_kind::enum_index;
   }
   if( iequals( t, "STRING" ) || iequals( t, "TEXT" ) || is_varchar( t ) ) {
      return value_kind::text;
   }
   return value_kind::unknown;
}

bool is_known_type( std::string_view t ) noexcept
{
   static constexpr const char* words[] = { "BOOLEAN", "INTEGER", "REAL", "ENUM", "DOUBLE", "STRING", "TEXT", "INT", "BIGINT" };
   for( const char* w : words ) {
      if( t == w ) {
         return true;
      }
   }
   return t.size() >= 10 && t.substr( 0, 8 ) == "VARCHAR(" && is_varchar( t );
}

bool is_integer_text( std::string_view t ) noexcept
{
   std::size_t i = 0;
   if( !t.empty() && ( t[ 0 ] == '+' || t[ 0 ] == '-' ) ) {
      i = 1;
   }
   if( i == t.size() ) {
      return false;
   }
   for( ; i < t.size(); ++i ) {
      if( !is_digit( t[ i ] ) ) {
         return false;
      }
   }
   return true;
}

bool is_real_text( std::string_view t ) noexcept
{
   return is_decimal( t, '.' ) || nonfinite_of( t ) != nonfinite::none;
}

std::optional< std::int64_t > parse_int64( std::string_view t ) noexcept
{
   if( !t.empty() && t.front() == '+' ) {
      t.remove_prefix( 1 );
   }
   std::int64_t v = 0;
   const auto [ p, ec ] = std::from_chars( t.data(), t.data() + t.size(), v );
   if( ec != std::errc() || p != t.data() + t.size() || t.empty() ) {
      return std::nullopt;
   }
   return v;
}

std::optional< std::uint64_t > parse_uint64( std::string_view t ) noexcept
{
   if( !t.empty() && t.front() == '+' ) {
      t.remove_prefix( 1 );
   }
   std::uint64_t v = 0;
   const auto [ p, ec ] = std::from_chars( t.data(), t.data() + t.size(), v );
   if( ec != std::errc() || p != t.data() + t.size() || t.empty() ) {
      return std::nullopt;
   }
   return v;
}

std::optional< double > parse_double( std::string_view t ) noexcept
{
   switch( nonfinite_of( t ) ) {
      case nonfinite::nan:
         return std::nan( "" );
      case nonfinite::pos_inf:
         return HUGE_VAL;
      case nonfinite::neg_inf:
         return -HUGE_VAL;
      case nonfinite::none:
         break;
   }
   if( !is_decimal( t, '.' ) ) {
      return std::nullopt;
   }
   if( t.front() == '+' ) {
      t.remove_prefix( 1 );
   }
   double v = 0;
   const auto [ p, ec ] = std::from_chars( t.data(), t.data() + t.size(), v );
   if( p != t.data() + t.size() ) {
      return std::nullopt;
   }
   if( ec == std::errc::result_out_of_range ) {
      // 1e999 and 1e-999: what strtod gives (and SQLite stores).
      return std::strtod( std::string( t ).c_str(), nullptr );
   }
   if( ec != std::errc() ) {
      return std::nullopt;
   }
   return v;
}

stored_text read_stored_text( std::string_view text, value_kind kind ) noexcept
{
   using tag = stored_text::tag;
   if( text.empty() ) {
      return { tag::null };
   }
   if( kind == value_kind::text ) {
      return { tag::text };
   }
   // Before the type: NULL in every numeric column, BOOLEAN and ENUM too (merge's rule).
   if( nonfinite_of( text ) != nonfinite::none ) {
      return { tag::nonfinite };
   }
   const bool any = kind == value_kind::unknown;
   if( ( any || kind == value_kind::boolean ) && ( text == "true" || text == "false" ) ) {
      return { tag::boolean_word, text == "true" ? 1.0 : 0.0 };
   }
   if( kind == value_kind::boolean || kind == value_kind::integer || kind == value_kind::enum_index ) {
      const typed_value v = interpret( text, kind );
      if( v.t == typed_value::tag::boolean ) {
         return { tag::number, v.b ? 1.0 : 0.0 };
      }
      if( v.t == typed_value::tag::integer ) {
         return { tag::number, double( v.i ) };
      }
      return v.t == typed_value::tag::real ? stored_text{ tag::number, v.r } : stored_text{ tag::text };   // real: beyond 64 bits
   }
   const typed_value v = interpret( text, value_kind::real );
   if( v.t != typed_value::tag::real ) {
      return { tag::text };
   }
   return { v.comma_decimal ? tag::comma_decimal : tag::number, v.r };
}

typed_value interpret( std::string_view text, value_kind kind ) noexcept
{
   typed_value v;
   v.s = text;
   if( text.empty() ) {
      v.t = typed_value::tag::missing;
      return v;
   }
   if( kind == value_kind::text || kind == value_kind::unknown ) {
      v.t = typed_value::tag::text;
      return v;
   }
   if( const nonfinite nf = nonfinite_of( text ); nf != nonfinite::none ) {
      if( kind == value_kind::boolean || kind == value_kind::enum_index ) {
         v.t = typed_value::tag::invalid;
         return v;
      }
      v.t = nf == nonfinite::nan ? typed_value::tag::nan : ( nf == nonfinite::pos_inf ? typed_value::tag::pos_inf : typed_value::tag::neg_inf );
      v.nonstandard = !( text == "nan" || text == "inf" );
      return v;
   }
   switch( kind ) {
      case value_kind::boolean:
         if( text == "0" || text == "1" ) {
            v.t = typed_value::tag::boolean;
            v.b = text == "1";
         }
         else if( text == "true" || text == "false" ) {
            v.t = typed_value::tag::boolean;
            v.b = text == "true";
            v.nonstandard = true;
         }
         else {
            v.t = typed_value::tag::invalid;
         }
         return v;
      case value_kind::integer:
      case value_kind::enum_index:
         if( is_integer_text( text ) ) {
            if( const auto i = parse_int64( text ) ) {
               v.t = typed_value::tag::integer;
               v.i = *i;
            }
            else {
               // Beyond 64 bits: SQLite would store it as a REAL too.
               v.t = kind == value_kind::integer ? typed_value::tag::real : typed_value::tag::invalid;
               v.r = std::strtod( std::string( text ).c_str(), nullptr );
            }
         }
         else {
            v.t = typed_value::tag::invalid;
         }
         return v;
      case value_kind::real:
         if( const auto d = parse_double( text ) ) {
            v.t = typed_value::tag::real;
            v.r = *d;
            v.sentinel = std::fabs( *d ) >= 1.79769e308 && std::isfinite( *d );
         }
         else if( is_decimal( text, ',' ) && text.find( ',' ) != std::string_view::npos ) {
            std::string copy( text );
            copy[ copy.find( ',' ) ] = '.';
            v.t = typed_value::tag::real;
            v.r = std::strtod( copy.c_str(), nullptr );
            v.comma_decimal = true;
         }
         else {
            v.t = typed_value::tag::invalid;
         }
         return v;
      case value_kind::text:
      case value_kind::unknown:
         break;
   }
   v.t = typed_value::tag::text;
   return v;
}

std::string_view format_shortest( double v, char ( &buffer )[ 32 ] ) noexcept
{
   const auto [ p, ec ] = std::to_chars( buffer, buffer + sizeof( buffer ), v );
   if( ec != std::errc() ) {
      return {};
   }
   return std::string_view( buffer, std::size_t( p - buffer ) );
}

}  // namespace benchlog
