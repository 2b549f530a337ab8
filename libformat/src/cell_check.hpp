// How the validator checks one value: check_cell says exactly what a cell is
// (and so which diagnostic it gets); the plain_* scanners below accept, in one
// pass over a whole row's bytes, only rows on which check_cell would say "ok"
// for every cell, so that the validator runs the exact per-cell path only for
// rows where something is unusual. plain_rows.hpp reaches the same verdicts from
// bit masks of the whole row, faster; these scanners remain its reference (its
// tests) and its fallback (CPUs without BMI2, columns of text, cells it leaves).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "benchlog/detail/byte_masks.hpp"
#include "benchlog/value.hpp"

namespace benchlog::detail {

// What a cell is, found without converting it (validation must run at memory speed).
enum class cell_check { ok, nonstandard, comma, sentinel, bad };

inline bool all_digits( std::string_view t ) noexcept
{
   if( t.empty() ) {
      return false;
   }
   for( char c : t ) {
      if( c < '0' || c > '9' ) {
         return false;
      }
   }
   return true;
}

cell_check check_cell( std::string_view t, value_kind kind, std::size_t enum_size ) noexcept;

// Fast path for the common REAL cell: plain decimal digits with one point.
inline bool plain_decimal( std::string_view t ) noexcept
{
   std::size_t i = ( !t.empty() && t[ 0 ] == '-' ) ? 1 : 0;
   bool digit = false;
   bool point = false;
   for( ; i < t.size(); ++i ) {
      const char c = t[ i ];
      if( c >= '0' && c <= '9' ) {
         digit = true;
      }
      else if( c == '.' && !point ) {
         point = true;
      }
      else {
         return false;
      }
   }
   return digit && !( t.size() >= 7 && t.compare( t[ 0 ] == '-' ? 1 : 0, 7, "1.79769" ) == 0 );
}

// One column as the plain scanners check it.
struct column_rule {
   value_kind kind = value_kind::unknown;
   std::size_t enum_size = 0;   // ENUM: the number of values, 0 = not declared
};

// Consumes a cell of a BOOLEAN, INTEGER, ENUM or REAL column at p when it has
// a form check_cell certainly calls ok: 0|1; [+-]digits; at most 9 digits below
// the enum's size; [-](digits[.digits]|.digits) or (digits[.digits]|.digits)
// e[+-]digits, but nothing that starts like DBL_MAX (1.797...). False for
// anything else (then the caller takes the exact path).
BENCHLOG_ALWAYS_INLINE bool plain_number( const char*& p, const char* end, const column_rule& c ) noexcept
{
   const char* const start = p;
   switch( c.kind ) {
      case value_kind::boolean:
         if( p < end && ( *p == '0' || *p == '1' ) ) {
            ++p;
            return true;
         }
         return false;
      case value_kind::integer: {
         if( p < end && ( *p == '-' || *p == '+' ) ) {
            ++p;
         }
         const char* const digits = p;
         p = byte_mask::skip_digits( p, end );
         return p > digits;
      }
      case value_kind::enum_index: {
         // A few digits: read and valued in one loop (past 9 digits v may wrap; the row is not plain then).
         std::size_t v = 0;
         while( p < end && static_cast< unsigned char >( *p - '0' ) < 10 ) {
            v = v * 10 + std::size_t( *p - '0' );
            ++p;
         }
         const std::size_t n = std::size_t( p - start );
         return n != 0 && n <= 9 && ( c.enum_size == 0 || v < c.enum_size );
      }
      case value_kind::real: {
         const bool negative = p < end && *p == '-';
         if( negative ) {
            ++p;
         }
         const char* const mantissa = p;
         p = byte_mask::skip_digits( p, end );
         std::size_t digits = std::size_t( p - mantissa );
         if( p < end && *p == '.' ) {
            const char* const fraction = ++p;
            p = byte_mask::skip_digits( p, end );
            digits += std::size_t( p - fraction );
         }
         if( digits == 0 || ( p - mantissa >= 5 && std::memcmp( mantissa, "1.797", 5 ) == 0 ) ) {
            return false;
         }
         if( p < end && ( *p == 'e' || *p == 'E' ) ) {
            // A signed number with an exponent goes through interpret(): not plain.
            if( negative ) {
               return false;
            }
            ++p;
            if( p < end && ( *p == '-' || *p == '+' ) ) {
               ++p;
            }
            const char* const exponent = p;
            p = byte_mask::skip_digits( p, end );
            return p > exponent;
         }
         return true;
      }
      case value_kind::text:
      case value_kind::unknown:
         break;
   }
   return false;
}

// The length of the cell at p when it is certainly plain and ends at the first
// `stop` byte among the next 16 (all digits, or digits with one point: most
// cells), found with a few SSE2 instructions instead of a loop per byte; -1 when
// unsure (then plain_number decides). Reads 16 bytes: p + 16 <= readable_end.
BENCHLOG_ALWAYS_INLINE int quick_number( const char* p, const char* readable_end, const column_rule& c, char stop ) noexcept
{
#if defined( __SSE2__ )
   if( readable_end - p < 16 ) {
      return -1;
   }
   byte_mask::word m{};
   byte_mask::add_16< byte_mask::digit_bytes | byte_mask::separator_bytes >( m, p, 0, stop );
   const auto digits = unsigned( m.digit );
   const auto stops = unsigned( m.separator );
   if( stops == 0 ) {
      return -1;
   }
   const int length = __builtin_ctz( stops );
   const unsigned other = ( ( 1u << length ) - 1 ) & ~digits;   // the cell's non-digits
   switch( c.kind ) {
      case value_kind::boolean:
         return length == 1 && ( p[ 0 ] == '0' || p[ 0 ] == '1' ) ? 1 : -1;
      case value_kind::integer:
         return length > 0 && other == 0 ? length : -1;
      case value_kind::enum_index: {
         if( length == 0 || length > 9 || other != 0 ) {
            return -1;
         }
         std::size_t n = 0;
         for( int i = 0; i < length; ++i ) {
            n = n * 10 + std::size_t( p[ i ] - '0' );
         }
         return c.enum_size == 0 || n < c.enum_size ? length : -1;
      }
      case value_kind::real: {
         if( length == 0 ) {
            return -1;
         }
         if( other == 0 ) {
            return length;
         }
         byte_mask::word points{};
         byte_mask::add_16< byte_mask::point_bytes >( points, p, 0, stop );
         const auto dots = unsigned( points.point );
         // One point and digits, at least one of them; nothing that starts like DBL_MAX.
         if( ( other & ( other - 1 ) ) == 0 && ( other & dots ) != 0 && length > 1 && !( length >= 5 && std::memcmp( p, "1.797", 5 ) == 0 ) ) {
            return length;
         }
         return -1;
      }
      case value_kind::text:
      case value_kind::unknown:
         break;
   }
   return -1;
#else
   ( void )p;
   ( void )readable_end;
   ( void )c;
   ( void )stop;
   return -1;
#endif
}

// A number cell ending at `stop`: the quick check, else the byte loop.
BENCHLOG_ALWAYS_INLINE bool skip_plain_number( const char*& p, const char* end, const char* readable_end, const column_rule& c, char stop ) noexcept
{
   const int n = quick_number( p, readable_end, c, stop );
   if( n >= 0 ) {
      p += n;
      return true;
   }
   return plain_number( p, end, c );
}

// The cell [start, stop) of a row that the masks did not settle, checked exactly.
inline bool plain_cell( const char* row, std::size_t start, std::size_t stop, const column_rule& c ) noexcept
{
   const char* p = row + start;
   return plain_number( p, row + stop, c ) && p == row + stop;
}

inline bool is_text_kind( value_kind k ) noexcept
{
   return k == value_kind::text || k == value_kind::unknown;
}

// A run row "c1; c2; ...; cK; " with exactly one cell per column, each plain.
// The bytes up to readable_end (at least the row's end) may be read.
inline bool plain_run_row( std::string_view line, const char* readable_end, const std::vector< column_rule >& columns ) noexcept
{
   const char* p = line.data();
   const char* const end = p + line.size();
   for( const column_rule& c : columns ) {
      if( is_text_kind( c.kind ) ) {
         // Any text up to the next "; " (split_run_row cuts there too).
         while( true ) {
            const void* semi = std::memchr( p, ';', std::size_t( end - p ) );
            if( semi == nullptr ) {
               return false;
            }
            p = static_cast< const char* >( semi );
            if( end - p >= 2 && p[ 1 ] == ' ' ) {
               break;
            }
            ++p;
         }
      }
      else if( !skip_plain_number( p, end, readable_end, c, ';' ) ) {
         return false;
      }
      if( end - p < 2 || p[ 0 ] != ';' || p[ 1 ] != ' ' ) {
         return false;
      }
      p += 2;
   }
   return p == end;
}

// A progress row "v1,...,vP,;v1,...,vP,;..." (at least one sample), each value
// plain, and at most `max_times` samples whose time values (column time_column,
// if any) are all different; their views go to times[].
inline bool plain_progress_row( std::string_view line, const char* readable_end, const std::vector< column_rule >& columns, std::size_t time_column, std::string_view* times, std::size_t max_times ) noexcept
{
   if( columns.empty() || line.empty() ) {
      return false;
   }
   const char* p = line.data();
   const char* const end = p + line.size();
   std::size_t samples = 0;
   while( p < end ) {
      if( samples == max_times ) {
         return false;
      }
      for( std::size_t k = 0; k < columns.size(); ++k ) {
         const char* const value = p;
         if( is_text_kind( columns[ k ].kind ) ) {
            while( p < end && *p != ',' && *p != ';' ) {
               ++p;
            }
         }
         else if( !skip_plain_number( p, end, readable_end, columns[ k ], ',' ) ) {
            return false;
         }
         if( p == end || *p != ',' ) {
            return false;
         }
         if( k == time_column ) {
            const std::string_view t( value, std::size_t( p - value ) );
            for( std::size_t j = 0; j < samples; ++j ) {
               if( times[ j ] == t ) {
                  return false;
               }
            }
            times[ samples ] = t;
         }
         ++p;
      }
      if( p == end || *p != ';' ) {
         return false;
      }
      ++p;
      ++samples;
   }
   return true;
}

}  // namespace benchlog::detail
