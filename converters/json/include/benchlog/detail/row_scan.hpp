// A row's cells found and classified in one pass over its bytes, for the
// converters: the parser does not split the rows for them (wants_cells() false),
// since a writer that knows the separator and the number syntax at once copies
// a number cell with a single scan. The cuts are the parser's (spec/format.md):
// a run row "v1; v2; ...; vK; " at each "; " (an empty row has no cells), a
// progress row "a,b,;a,b,;" at each ';', then at each ','.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "benchlog/limits.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/value.hpp"

// Inlined into the row loop: a call per cell cost a fifth of the scan.
#if defined( __GNUC__ )
#define BENCHLOG_ROW_SCAN_INLINE inline __attribute__( ( always_inline ) )
#else
#define BENCHLOG_ROW_SCAN_INLINE inline
#endif

namespace benchlog::detail {

// How a converter may copy a cell's text: `integer` and `decimal` follow JSON's
// number grammar, stay below 1e309 (no reader overflows) and are not "-0".
enum class number_class : unsigned char { other, integer, decimal };

struct scanned_cell {
   const char* data = nullptr;
   std::uint32_t size = 0;
   number_class kind = number_class::other;
   bool long_digits = false;   // more than 15 significant digits: a double may not give the text back
   std::string_view text() const noexcept { return std::string_view( data, size ); }
};

// The classes a column of this kind copies as they are, as bits 1 << class:
// a REAL any number, an INTEGER or ENUM index the integers.
constexpr unsigned copied_classes( value_kind kind ) noexcept
{
   return kind == value_kind::real ? ( 1u << unsigned( number_class::integer ) ) | ( 1u << unsigned( number_class::decimal ) )
        : kind == value_kind::integer || kind == value_kind::enum_index ? 1u << unsigned( number_class::integer )
                                                                          : 0u;
}

inline bool copied( unsigned classes, number_class c ) noexcept
{
   return ( classes >> unsigned( c ) ) & 1u;
}

struct number_scan {
   const char* stop = nullptr;   // where the number ends (when kind is not other)
   number_class kind = number_class::other;
   bool long_digits = false;
};

// The end of the run of digits at p: eight bytes at a time while they are in
// [p, end) (a byte is a digit when its high nibble is 3 and adding 6 keeps it so).
BENCHLOG_ROW_SCAN_INLINE const char* skip_digits( const char* p, const char* end ) noexcept
{
   constexpr std::uint64_t high = 0xF0F0F0F0F0F0F0F0u;
   constexpr std::uint64_t threes = 0x3030303030303030u;
   constexpr std::uint64_t sixes = 0x0606060606060606u;
   while( end - p >= 8 ) {
      std::uint64_t x;
      std::memcpy( &x, p, 8 );
      // Little-endian: the lowest set bit is the first byte that is not a digit.
      // (A carry of +6 only reaches bytes after a non-digit.)
      const std::uint64_t other = ( ( x & high ) ^ threes ) | ( ( ( x + sixes ) & high ) ^ threes );
      if( other != 0 ) {
         return p + ( __builtin_ctzll( other ) >> 3 );
      }
      p += 8;
   }
   while( p < end && static_cast< unsigned char >( *p - '0' ) < 10 ) {
      ++p;
   }
   return p;
}

// The number that starts at p: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
BENCHLOG_ROW_SCAN_INLINE number_scan scan_number( const char* p, const char* end ) noexcept
{
   number_scan r;
   const char* const start = p;
   if( p < end && *p == '-' ) {
      ++p;
   }
   if( p == end ) {
      return r;
   }
   const char* const int_begin = p;
   if( *p == '0' ) {
      ++p;
   }
   else if( static_cast< unsigned char >( *p - '0' ) < 10 ) {
      p = skip_digits( p + 1, end );
   }
   else {
      return r;
   }
   const long int_digits = *int_begin == '0' ? 0 : long( p - int_begin );
   long fraction_digits = 0;
   const char* fraction = p;
   if( p < end && *p == '.' ) {
      fraction = ++p;
      p = skip_digits( p, end );
      if( p == fraction ) {
         return r;
      }
      fraction_digits = long( p - fraction );
   }
   bool integer = fraction_digits == 0;
   long exponent = 0;
   bool has_exponent = false;
   if( p < end && ( *p == 'e' || *p == 'E' ) ) {
      ++p;
      bool negative = false;
      if( p < end && ( *p == '+' || *p == '-' ) ) {
         negative = *p == '-';
         ++p;
      }
      const char* const digits = p;
      while( p < end && static_cast< unsigned char >( *p - '0' ) < 10 ) {
         if( exponent < 100000 ) {
            exponent = exponent * 10 + ( *p - '0' );
         }
         ++p;
      }
      if( p == digits ) {
         return r;
      }
      exponent = negative ? -exponent : exponent;
      integer = false;
      has_exponent = true;
   }
   long significant = int_digits + fraction_digits;
   if( int_digits == 0 && ( has_exponent || fraction_digits > 15 ) ) {
      // 0.000123: the zeros after the point are neither significant nor magnitude.
      long zeros = 0;
      while( zeros < fraction_digits && fraction[ zeros ] == '0' ) {
         ++zeros;
      }
      significant = fraction_digits - zeros;
      if( exponent - zeros >= 309 ) {
         return r;   // may overflow a double: the writers decide with strtod
      }
   }
   else if( ( int_digits > 0 ? int_digits : 0 ) + exponent >= 309 ) {
      return r;
   }
   if( integer && p - start == 2 && *start == '-' && start[ 1 ] == '0' ) {
      return r;   // "-0"
   }
   r.stop = p;
   r.kind = integer ? number_class::integer : number_class::decimal;
   r.long_digits = significant > 15;
   return r;
}

inline scanned_cell scanned( const char* begin, const char* end, const number_scan& n ) noexcept
{
   scanned_cell c;
   c.data = begin;
   c.size = std::uint32_t( end - begin );
   if( n.kind != number_class::other && n.stop == end ) {
      c.kind = n.kind;
      c.long_digits = n.long_digits;
   }
   return c;
}

inline scanned_cell classify( std::string_view text ) noexcept
{
   const char* const end = text.data() + text.size();
   return scanned( text.data(), end, scan_number( text.data(), end ) );
}

// The first "; " in [p, end), or nullptr.
inline const char* find_separator( const char* p, const char* end ) noexcept
{
   for( ; p + 1 < end; ++p ) {
      if( *p == ';' && p[ 1 ] == ' ' ) {
         return p;
      }
   }
   return nullptr;
}

// The cells of a run row (at most max_cells: the rest stays in the last, as the
// parser cuts with its default limits). Returns true when the row ended with "; ".
inline bool scan_run_row( std::string_view row, std::vector< scanned_cell >& cells, std::size_t max_cells = limits{}.max_properties + 1 )
{
   cells.clear();
   if( row.empty() ) {
      return true;
   }
   bool trailing = false;
   if( row.size() >= 2 && row[ row.size() - 2 ] == ';' && row.back() == ' ' ) {
      row.remove_suffix( 2 );
      trailing = true;
   }
   const char* p = row.data();
   const char* const end = p + row.size();
   while( true ) {
      if( cells.size() + 1 >= max_cells ) {
         cells.push_back( classify( std::string_view( p, std::size_t( end - p ) ) ) );
         break;
      }
      const number_scan n = scan_number( p, end );
      if( n.kind != number_class::other ) {
         if( n.stop == end ) {
            cells.push_back( scanned( p, end, n ) );
            break;
         }
         if( *n.stop == ';' && n.stop + 1 < end && n.stop[ 1 ] == ' ' ) {
            cells.push_back( scanned( p, n.stop, n ) );
            p = n.stop + 2;
            continue;
         }
      }
      const char* const cut = find_separator( p, end );
      if( cut == nullptr ) {
         cells.push_back( classify( std::string_view( p, std::size_t( end - p ) ) ) );
         break;
      }
      cells.push_back( classify( std::string_view( p, std::size_t( cut - p ) ) ) );
      p = cut + 2;
   }
   return trailing;
}

// A run row's classified cells: those the parser split (a replay hands them in),
// else a scan of its line. Returns whether the row ended with "; "; text_size
// gets the cells' bytes at most (what a writer reserves for them).
inline bool cells_of_run( const run_view& row, std::vector< scanned_cell >& cells, std::size_t& text_size )
{
   if( row.cells == nullptr ) {
      text_size = row.line.size();
      return scan_run_row( row.line, cells );
   }
   cells.clear();
   text_size = 0;
   for( const std::string_view c : *row.cells ) {
      cells.push_back( classify( c ) );
      text_size += c.size();
   }
   return row.trailing_separator;
}

// The samples of a progress row, each a list of values; `samples` keeps the
// capacity of earlier rows and is resized to this row's samples.
inline void scan_progress_row( std::string_view row, std::vector< std::vector< std::string_view > >& samples )
{
   std::size_t count = 0;
   for( std::size_t start = 0; start < row.size(); ) {
      std::size_t semi = row.find( ';', start );
      if( semi == std::string_view::npos ) {
         semi = row.size();
      }
      std::string_view sample = row.substr( start, semi - start );
      start = semi + 1;
      if( count == samples.size() ) {
         samples.emplace_back();
      }
      auto& values = samples[ count++ ];
      values.clear();
      if( !sample.empty() && sample.back() == ',' ) {
         sample.remove_suffix( 1 );
      }
      for( std::size_t v = 0;; ) {
         const std::size_t comma = sample.find( ',', v );
         values.push_back( sample.substr( v, comma == std::string_view::npos ? std::string_view::npos : comma - v ) );
         if( comma == std::string_view::npos ) {
            break;
         }
         v = comma + 1;
      }
   }
   samples.resize( count );
}

// The same samples with each value classified in the one pass: a number's scan
// stops at the ',' or ';' after it, so only the other values are looked at twice.
inline void scan_progress_cells( std::string_view row, std::vector< std::vector< scanned_cell > >& samples )
{
   std::size_t count = 0;
   const char* p = row.data();
   const char* const end = p + row.size();
   while( p < end ) {
      if( count == samples.size() ) {
         samples.emplace_back();
      }
      auto& values = samples[ count++ ];
      values.clear();
      while( true ) {
         const number_scan n = scan_number( p, end );
         const char* q = n.kind != number_class::other ? n.stop : p;
         while( q < end && *q != ',' && *q != ';' ) {
            ++q;
         }
         values.push_back( scanned( p, q, n ) );
         if( q == end ) {
            p = end;
            break;
         }
         if( *q == ';' ) {
            p = q + 1;
            break;
         }
         if( q + 1 == end || q[ 1 ] == ';' ) {
            p = q + 1 == end ? end : q + 2;   // the sample's last ',' ends it
            break;
         }
         p = q + 1;
      }
   }
   samples.resize( count );
}

}  // namespace benchlog::detail
