// A row's cells found and classified for the converters (JSON, JSON Lines,
// CSV): the parser does not split the rows for them (wants_cells() false), since
// a writer that knows the separator and the number syntax at once copies a
// number cell without a second look. The cuts are the parser's (spec/format.md):
// a run row "v1; v2; ...; vK; " at each "; " (an empty row has no cells), a
// progress row "a,b,;a,b,;" at each ';', then at each ','. The cuts and the bytes
// that are not digits are bit masks of the row (row_masks, from byte_masks.hpp,
// the masks the validator checks); scan_number decides the few cells the masks
// leave open. Private to this build tree (benchlog::format_detail).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>
#include <vector>

#include "benchlog/limits.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/detail/output_buffer.hpp"
#include "benchlog/detail/byte_masks.hpp"
#include "benchlog/value.hpp"

namespace benchlog::detail {

// Where a row is cut: a run row at each "; ", a progress row at each ',' and ';'.
enum class cut_kind : unsigned char { run, progress };

class row_masks {
public:
   // The masks of the n bytes at p. A block is read in place when its 64
   // bytes and the one after are in the row, or before `readable` (the end of
   // the memory that holds the row, when the caller knows it); else from a
   // zeroed copy. Bits past the row are cleared either way.
   template< cut_kind kind >
   void build( const char* p, std::size_t n, const char* readable = nullptr )
   {
      m_words = ( n + 63 ) / 64;
      if( m_cut.size() < m_words + 1 ) {
         m_cut.resize( m_words + 1 );
         m_odd.resize( m_words + 1 );
      }
      const std::size_t in_place = readable != nullptr && readable >= p + n ? std::size_t( readable - p ) : n;
      // A "; " starts before the row's last byte; a ',' or ';' anywhere in it.
      const std::size_t cut_limit = kind == cut_kind::run && n > 0 ? n - 1 : n;
      std::uint64_t space_at_0 = 0;   // the ' ' of a "; " at the previous block's byte 63
      for( std::size_t w = 0; w < m_words; ++w ) {
         const std::size_t base = w * 64;
         const char* q = p + base;
         alignas( 16 ) char tail[ 80 ];
         if( base + 65 > in_place ) {
            std::memset( tail, 0, sizeof( tail ) );
            std::memcpy( tail, q, n - base );
            q = tail;
         }
         std::uint64_t cut;
         std::uint64_t other;
         block< kind >( q, cut, other );
         cut &= below( cut_limit - base );
         m_cut[ w ] = cut;
         m_odd[ w ] = other & ~cut & ~( kind == cut_kind::run ? ( cut << 1 ) | space_at_0 : 0 ) & below( n - base );
         space_at_0 = cut >> 63;
      }
      m_cut[ m_words ] = 0;
      m_odd[ m_words ] = 0;
   }

   std::size_t words() const noexcept { return m_words; }
   // Bit i of word w: byte 64 w + i starts a cut ("; ", ',' or ';').
   std::uint64_t cut_word( std::size_t w ) const noexcept { return m_cut[ w ]; }
   // Bit i of word w: byte 64 w + i is neither a digit nor part of a cut.
   std::uint64_t odd_word( std::size_t w ) const noexcept { return m_odd[ w ]; }

   // The first cut at or after byte s (s <= n), or n.
   std::size_t next_cut( std::size_t s, std::size_t n ) const noexcept
   {
      std::size_t w = s >> 6;
      std::uint64_t bits = m_cut[ w ] & ( ~std::uint64_t( 0 ) << ( s & 63 ) );
      while( bits == 0 ) {
         if( ++w >= m_words ) {
            return n;
         }
         bits = m_cut[ w ];
      }
      return w * 64 + std::size_t( __builtin_ctzll( bits ) );
   }

private:
   // The bits below k.
   static std::uint64_t below( std::size_t k ) noexcept { return k >= 64 ? ~std::uint64_t( 0 ) : ( std::uint64_t( 1 ) << k ) - 1; }

   // 64 bytes at q (and q[64] for a "; " at byte 63): the cut and the not-a-digit bits.
   template< cut_kind kind >
   static void block( const char* q, std::uint64_t& cut, std::uint64_t& other ) noexcept
   {
      using namespace byte_mask;
      if constexpr( kind == cut_kind::run ) {
         const word m = word_of_64< digit_bytes | semicolon_then_separator >( q, ' ' );
         cut = m.cut;
         other = ~m.digit;
      }
      else {
         const word m = word_of_64< digit_bytes | semicolon_or_separator >( q, ',' );
         cut = m.cut;
         other = ~m.digit;
      }
   }

   std::vector< std::uint64_t > m_cut;
   std::vector< std::uint64_t > m_odd;
   std::size_t m_words = 0;
};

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

// The number that starts at p: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
BENCHLOG_ALWAYS_INLINE number_scan scan_number( const char* p, const char* end ) noexcept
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
      p = byte_mask::skip_digits( p + 1, end );
   }
   else {
      return r;
   }
   const long int_digits = *int_begin == '0' ? 0 : long( p - int_begin );
   long fraction_digits = 0;
   const char* fraction = p;
   if( p < end && *p == '.' ) {
      fraction = ++p;
      p = byte_mask::skip_digits( p, end );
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

// The cells the masks leave open: out of line, so that the row loops keep
// their registers.
#if defined( __GNUC__ )
__attribute__( ( noinline ) )
#endif
inline void classify_slowly( scanned_cell& c, const char* s, std::size_t len ) noexcept
{
   c = scanned( s, s + len, scan_number( s, s + len ) );
}

// The set bits of x (baseline x86-64 has no popcnt; libgcc's is a call).
inline std::size_t bit_count( std::uint64_t x ) noexcept
{
   x = x - ( ( x >> 1 ) & 0x5555555555555555u );
   x = ( x & 0x3333333333333333u ) + ( ( x >> 2 ) & 0x3333333333333333u );
   x = ( x + ( x >> 4 ) ) & 0x0F0F0F0F0F0F0F0Fu;
   return std::size_t( ( x * 0x0101010101010101u ) >> 56 );
}

// A cell's class from its odd bytes (neither digits nor cuts: `odd` of them,
// the last at `last`): digits, or digits around one '.', after an optional
// '-', are decided here; anything else (an exponent, a long fraction of "0.")
// by scan_number, the same rules.
BENCHLOG_ALWAYS_INLINE void classify_odd( scanned_cell& c, const char* s, std::size_t len, std::size_t odd, std::size_t last ) noexcept
{
   c.data = s;
   c.size = std::uint32_t( len );
   std::size_t b = 0;   // the first digit
   if( odd != 0 && s[ 0 ] == '-' ) {
      b = 1;
      --odd;
   }
   if( len < 64 ) {
      if( odd == 0 ) {
         const std::size_t digits = len - b;
         const bool ok = digits != 0 && ( s[ b ] != '0' || ( digits == 1 && b == 0 ) );   // not "", "-", "007", "-0"
         c.kind = ok ? number_class::integer : number_class::other;
         c.long_digits = ok && digits > 15;
         return;
      }
      if( odd == 1 && s[ last ] == '.' ) {
         const std::size_t int_size = last - b;
         const std::size_t fraction = len - last - 1;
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
   classify_slowly( c, s, len );
}

// The cells of a run row (at most max_cells: the rest stays in the last, as the
// parser cuts with its default limits). Returns true when the row ended with "; ".
// `readable`: where the memory that holds the row ends, if the caller knows
// (see row_masks::build).
inline bool scan_run_row( std::string_view row, std::vector< scanned_cell >& cells, row_masks& masks, const char* readable = nullptr, std::size_t max_cells = limits{}.max_properties + 1 )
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
   masks.build< cut_kind::run >( p, end, readable );
   std::size_t count = 1;
   for( std::size_t w = 0; w < masks.words(); ++w ) {
      count += bit_count( masks.cut_word( w ) );
   }
   if( count > max_cells ) {
      // More cells than a planner may have: the rest stays in the last.
      cells.clear();
      for( std::size_t s = 0;; ) {
         const std::size_t e = cells.size() + 1 >= max_cells ? end : masks.next_cut( s, end );
         cells.push_back( classify( std::string_view( p + s, e - s ) ) );
         if( e == end ) {
            break;
         }
         s = e + 2;
      }
      return trailing;
   }
   cells.resize( count );
   scanned_cell* out = cells.data();
   std::size_t s = 0;      // where the cell starts
   std::size_t odd = 0;    // its odd bytes so far
   std::size_t last = 0;   // the last of them
   for( std::size_t w = 0; w < masks.words(); ++w ) {
      const std::uint64_t cut = masks.cut_word( w );
      for( std::uint64_t bits = cut | masks.odd_word( w ); bits != 0; bits &= bits - 1 ) {
         const std::size_t at = w * 64 + std::size_t( __builtin_ctzll( bits ) );
         if( cut & bits & ( 0 - bits ) ) {
            classify_odd( *out++, p + s, at - s, odd, last - s );
            s = at + 2;   // a cut is followed by its ' ' inside the row
            odd = 0;
         }
         else {
            ++odd;
            last = at;
         }
      }
   }
   classify_odd( *out, p + s, end - s, odd, last - s );
   return trailing;
}

inline bool scan_run_row( std::string_view row, std::vector< scanned_cell >& cells, std::size_t max_cells = limits{}.max_properties + 1 )
{
   row_masks masks;
   return scan_run_row( row, cells, masks, nullptr, max_cells );
}

// A run row's classified cells: those the parser split (a replay hands them in),
// else a scan of its line. Returns whether the row ended with "; "; text_size
// gets the cells' bytes at most (what a writer reserves for them).
inline bool cells_of_run( const run_view& row, std::vector< scanned_cell >& cells, row_masks& masks, std::size_t& text_size, const char* readable = nullptr )
{
   if( row.cells == nullptr ) {
      text_size = row.line.size();
      return scan_run_row( row.line, cells, masks, readable );
   }
   cells.clear();
   text_size = 0;
   for( const std::string_view c : *row.cells ) {
      cells.push_back( classify( c ) );
      text_size += c.size();
   }
   return row.trailing_separator;
}

// Where the memory that holds a row ends: the input's end when the row lies in
// it (the input as on_begin gave it), else the row's own end. A scan's loads,
// and a cell's 16-byte copy, may read up to there.
inline const char* readable_end( std::string_view line, std::string_view input ) noexcept
{
   const char* const end = line.data() + line.size();
   const bool inside = line.data() >= input.data() && end <= input.data() + input.size();
   return inside ? input.data() + input.size() : end;
}

// Runs a writer's row loop with whole moves (std::true_type) when 16 bytes
// from the start of any of the row's cells may be read (`readable`, see
// readable_end: at least 16 bytes past the row), else with exact copies.
template< typename Loop >
void with_moves( std::string_view line, const char* readable, Loop&& loop )
{
   if( readable != nullptr && readable - ( line.data() + line.size() ) >= 16 ) {
      loop( std::true_type() );
   }
   else {
      loop( std::false_type() );
   }
}

// Copies a cell that is written as it is: in one 16-byte move under
// with_moves' std::true_type (`to` has 16 bytes to spare), else exactly.
template< typename Whole >
BENCHLOG_ALWAYS_INLINE char* put_cell( char* to, const scanned_cell& cell, Whole whole ) noexcept
{
   if( whole && cell.size <= 16 ) {
      std::memcpy( to, cell.data, 16 );
      return to + cell.size;
   }
   return copy_piece( to, cell.data, cell.size );
}

// ".0" after a REAL column's integer (digits only would make readers type the
// column as integers), without a branch: both kinds alternate there. `to` has
// two bytes to spare either way.
BENCHLOG_ALWAYS_INLINE char* put_point_zero_if( char* to, bool integer_in_real ) noexcept
{
   to[ 0 ] = '.';
   to[ 1 ] = '0';
   return to + 2 * std::size_t( integer_in_real );
}

// A progress row's values, classified, sample after sample: sample k is
// values[ ends[ k - 1 ] ] .. values[ ends[ k ] - 1 ] (ends[ -1 ] = 0).
struct progress_cells {
   std::vector< scanned_cell > values;
   std::vector< std::size_t > ends;
};

// The samples of a progress row from the masks of the row; `readable` as for
// scan_run_row.
inline void scan_progress_cells( std::string_view row, progress_cells& cells, row_masks& masks, const char* readable = nullptr )
{
   const char* const p = row.data();
   const std::size_t n = row.size();
   masks.build< cut_kind::progress >( p, n, readable );
   std::size_t count = 1;   // values: at most one per cut, and the last
   for( std::size_t w = 0; w < masks.words(); ++w ) {
      count += bit_count( masks.cut_word( w ) );
   }
   cells.values.resize( count );
   cells.ends.clear();
   scanned_cell* const first = cells.values.data();
   scanned_cell* out = first;
   bool open = false;   // a sample has values and no end yet
   std::size_t s = 0;
   std::size_t odd = 0;
   std::size_t last = 0;
   for( std::size_t w = 0; w < masks.words(); ++w ) {
      const std::uint64_t cut = masks.cut_word( w );
      for( std::uint64_t bits = cut | masks.odd_word( w ); bits != 0; bits &= bits - 1 ) {
         const std::size_t at = w * 64 + std::size_t( __builtin_ctzll( bits ) );
         if( ( cut & bits & ( 0 - bits ) ) == 0 ) {
            ++odd;
            last = at;
            continue;
         }
         if( at < s ) {
            continue;   // the ';' after a sample's last ','
         }
         classify_odd( *out++, p + s, at - s, odd, last - s );
         odd = 0;
         if( p[ at ] == ';' || at + 1 == n || p[ at + 1 ] == ';' ) {
            // ";", or the sample's last ',' (before ';' or the row's end)
            cells.ends.push_back( std::size_t( out - first ) );
            open = false;
            s = p[ at ] == ';' || at + 1 == n ? at + 1 : at + 2;
         }
         else {
            open = true;
            s = at + 1;
         }
      }
   }
   if( open || s < n ) {
      classify_odd( *out++, p + s, n - s, odd, last - s );
      cells.ends.push_back( std::size_t( out - first ) );
   }
   cells.values.resize( std::size_t( out - first ) );
}

}  // namespace benchlog::detail
