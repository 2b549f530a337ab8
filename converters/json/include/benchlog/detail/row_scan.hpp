// A row's cells found and classified for the converters: the parser does not
// split the rows for them (wants_cells() false), since a writer that knows the
// separator and the number syntax at once copies a number cell without a
// second look. The cuts are the parser's (spec/format.md): a run row
// "v1; v2; ...; vK; " at each "; " (an empty row has no cells), a progress row
// "a,b,;a,b,;" at each ';', then at each ','. The cuts and the bytes that are
// not digits come from bit masks of the row (row_masks.hpp); scan_number
// decides the few cells the masks leave open.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "benchlog/limits.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/detail/output_buffer.hpp"
#include "benchlog/detail/row_masks.hpp"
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

// A cell's class from the bits of its bytes that are not digits (bit k: byte
// k, 0 < len <= 56): digits, or digits around one '.', after an optional '-',
// are decided here; anything else (an exponent, a long fraction of "0.") by
// scan_number, the same rules.
BENCHLOG_ROW_SCAN_INLINE void classify_masked( scanned_cell& c, const char* s, std::size_t len, std::uint64_t other ) noexcept
{
   c.data = s;
   c.size = std::uint32_t( len );
   const std::size_t b = s[ 0 ] == '-' ? 1 : 0;   // the first digit
   other &= ~std::uint64_t( b );
   if( other == 0 ) {
      const std::size_t digits = len - b;
      const bool ok = digits != 0 && ( s[ b ] != '0' || ( digits == 1 && b == 0 ) );   // not "-", "007", "-0"
      c.kind = ok ? number_class::integer : number_class::other;
      c.long_digits = ok && digits > 15;
      return;
   }
   if( ( other & ( other - 1 ) ) == 0 ) {
      const std::size_t dot = std::size_t( __builtin_ctzll( other ) );
      if( s[ dot ] == '.' ) {
         const std::size_t int_size = dot - b;
         const std::size_t fraction = len - dot - 1;
         const bool zero = s[ b ] == '0';
         if( int_size == 0 || fraction == 0 || ( zero && int_size > 1 ) ) {
            c.kind = number_class::other;   // ".5", "1.", "01.5"
            c.long_digits = false;
            return;
         }
         const std::size_t int_digits = zero ? 0 : int_size;
         if( int_digits > 0 || fraction <= 15 ) {
            c.kind = number_class::decimal;
            c.long_digits = int_digits + fraction > 15;
            return;
         }
      }
   }
   c = scanned( s, s + len, scan_number( s, s + len ) );
}

// The cell [s, e) of a row whose masks are built.
BENCHLOG_ROW_SCAN_INLINE void classify_cut( scanned_cell& c, const char* row, const row_masks& masks, std::size_t s, std::size_t e ) noexcept
{
   const std::size_t len = e - s;
   if( len - 1 >= 56 ) {
      c = len == 0 ? scanned_cell{ row + s, 0 } : classify( std::string_view( row + s, len ) );
      return;
   }
   classify_masked( c, row + s, len, masks.other_bits( s, len ) );
}

// The cells of a run row (at most max_cells: the rest stays in the last, as the
// parser cuts with its default limits). Returns true when the row ended with "; ".
inline bool scan_run_row( std::string_view row, std::vector< scanned_cell >& cells, row_masks& masks, std::size_t max_cells = limits{}.max_properties + 1 )
{
   if( row.empty() ) {
      cells.clear();
      return true;
   }
   std::size_t end = row.size();
   const bool trailing = end >= 2 && row[ end - 2 ] == ';' && row[ end - 1 ] == ' ';
   if( trailing ) {
      end -= 2;
   }
   const char* const p = row.data();
   masks.build< cut_kind::run >( p, end );
   std::size_t count = 1;
   for( std::size_t w = 0; w < masks.words(); ++w ) {
      count += std::size_t( __builtin_popcountll( masks.cut_word( w ) ) );
   }
   if( count > max_cells ) {
      // More cells than a planner may have: the rest stays in the last.
      cells.clear();
      for( std::size_t s = 0;; ) {
         if( cells.size() + 1 >= max_cells ) {
            cells.push_back( classify( std::string_view( p + s, end - s ) ) );
            break;
         }
         const std::size_t e = masks.next_cut( s, end );
         classify_cut( cells.emplace_back(), p, masks, s, e );
         if( e == end ) {
            break;
         }
         s = e + 2;
      }
      return trailing;
   }
   cells.resize( count );
   scanned_cell* out = cells.data();
   std::size_t s = 0;
   for( std::size_t w = 0; w < masks.words(); ++w ) {
      for( std::uint64_t bits = masks.cut_word( w ); bits != 0; bits &= bits - 1 ) {
         const std::size_t e = w * 64 + std::size_t( __builtin_ctzll( bits ) );
         classify_cut( *out++, p, masks, s, e );
         s = e + 2;   // a cut is followed by its ' ' inside the row
      }
   }
   classify_cut( *out, p, masks, s, end );
   return trailing;
}

inline bool scan_run_row( std::string_view row, std::vector< scanned_cell >& cells, std::size_t max_cells = limits{}.max_properties + 1 )
{
   row_masks masks;
   return scan_run_row( row, cells, masks, max_cells );
}

// A run row's classified cells: those the parser split (a replay hands them in),
// else a scan of its line. Returns whether the row ended with "; "; text_size
// gets the cells' bytes at most (what a writer reserves for them).
inline bool cells_of_run( const run_view& row, std::vector< scanned_cell >& cells, row_masks& masks, std::size_t& text_size )
{
   if( row.cells == nullptr ) {
      text_size = row.line.size();
      return scan_run_row( row.line, cells, masks );
   }
   cells.clear();
   text_size = 0;
   for( const std::string_view c : *row.cells ) {
      cells.push_back( classify( c ) );
      text_size += c.size();
   }
   return row.trailing_separator;
}

// How far from a cell's start a 16-byte copy may read: to the end of the input
// that holds the row (as on_begin gave it), else to the row's end; nowhere for
// the cells a replay hands in (each its own string).
inline const char* readable_end( const run_view& row, std::string_view input ) noexcept
{
   if( row.cells != nullptr ) {
      return nullptr;
   }
   const char* const end = row.line.data() + row.line.size();
   const bool inside = row.line.data() >= input.data() && end <= input.data() + input.size();
   return inside ? input.data() + input.size() : end;
}

// Copies a cell in one 16-byte move when it may (see readable_end; `to` has
// 16 bytes to spare), else exactly.
BENCHLOG_ROW_SCAN_INLINE char* copy_cell( char* to, const scanned_cell& cell, const char* readable ) noexcept
{
   if( cell.size <= 16 && readable != nullptr && readable - cell.data >= 16 ) {
      std::memcpy( to, cell.data, 16 );
      return to + cell.size;
   }
   return copy_piece( to, cell.data, cell.size );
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

// The same samples with each value classified, from the masks of the row.
inline void scan_progress_cells( std::string_view row, std::vector< std::vector< scanned_cell > >& samples, row_masks& masks )
{
   std::size_t count = 0;
   const char* const p = row.data();
   const std::size_t n = row.size();
   masks.build< cut_kind::progress >( p, n );
   for( std::size_t s = 0; s < n; ) {
      if( count == samples.size() ) {
         samples.emplace_back();
      }
      auto& values = samples[ count++ ];
      values.clear();
      while( true ) {
         const std::size_t q = masks.next_cut( s, n );
         classify_cut( values.emplace_back(), p, masks, s, q );
         if( q == n ) {
            s = n;
            break;
         }
         if( p[ q ] == ';' ) {
            s = q + 1;
            break;
         }
         if( q + 1 == n || p[ q + 1 ] == ';' ) {
            s = q + 1 == n ? n : q + 2;   // the sample's last ',' ends it
            break;
         }
         s = q + 1;
      }
   }
   samples.resize( count );
}

inline void scan_progress_cells( std::string_view row, std::vector< std::vector< scanned_cell > >& samples )
{
   row_masks masks;
   scan_progress_cells( row, samples, masks );
}

}  // namespace benchlog::detail
