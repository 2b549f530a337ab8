// The shape of a number's text, found in one scan: the converters copy a cell
// verbatim when its text already is what they would write.
#pragma once

#include <cstddef>
#include <string_view>

namespace benchlog::detail {

struct number_shape {
   bool json = false;          // matches JSON's number grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
   bool integer = false;       // JSON syntax without fraction or exponent
   int significant = 0;        // significant digits (leading zeros not counted), saturates at 1000
   long magnitude = 0;         // decimal exponent of the leading digit + 1 (123.4 -> 3, 0.05 -> -1), saturated
};

inline number_shape shape_of( std::string_view t ) noexcept
{
   number_shape s;
   std::size_t i = 0;
   const std::size_t n = t.size();
   if( i < n && t[ i ] == '-' ) {
      ++i;
   }
   if( i == n ) {
      return s;
   }
   const auto digit = []( char c ) { return c >= '0' && c <= '9'; };
   long int_digits = 0;        // integer-part digits after leading zeros
   long leading_fraction_zeros = 0;
   bool seen_nonzero = false;
   if( t[ i ] == '0' ) {
      ++i;
   }
   else if( digit( t[ i ] ) ) {
      while( i < n && digit( t[ i ] ) ) {
         ++int_digits;
         seen_nonzero = true;
         if( s.significant < 1000 ) {
            ++s.significant;
         }
         ++i;
      }
   }
   else {
      return s;
   }
   bool fraction = false;
   if( i < n && t[ i ] == '.' ) {
      ++i;
      fraction = true;
      if( i == n || !digit( t[ i ] ) ) {
         return s;
      }
      while( i < n && digit( t[ i ] ) ) {
         if( seen_nonzero || t[ i ] != '0' ) {
            seen_nonzero = true;
            if( s.significant < 1000 ) {
               ++s.significant;
            }
         }
         else {
            ++leading_fraction_zeros;
         }
         ++i;
      }
   }
   long exponent = 0;
   bool has_exponent = false;
   if( i < n && ( t[ i ] == 'e' || t[ i ] == 'E' ) ) {
      ++i;
      has_exponent = true;
      bool negative = false;
      if( i < n && ( t[ i ] == '+' || t[ i ] == '-' ) ) {
         negative = t[ i ] == '-';
         ++i;
      }
      if( i == n || !digit( t[ i ] ) ) {
         return s;
      }
      while( i < n && digit( t[ i ] ) ) {
         if( exponent < 100000 ) {
            exponent = exponent * 10 + ( t[ i ] - '0' );
         }
         ++i;
      }
      if( negative ) {
         exponent = -exponent;
      }
   }
   if( i != n ) {
      return s;
   }
   s.json = true;
   s.integer = !fraction && !has_exponent;
   s.magnitude = ( int_digits > 0 ? int_digits : -leading_fraction_zeros ) + exponent;
   return s;
}

// True when strtod of a JSON-syntax text may overflow a double (the caller then checks).
inline bool may_overflow( const number_shape& s ) noexcept
{
   return s.magnitude >= 309;
}

}  // namespace benchlog::detail
