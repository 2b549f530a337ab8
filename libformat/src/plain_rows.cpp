#include "plain_rows.hpp"

#include <cstring>

#if defined( __x86_64__ ) && defined( __GNUC__ )
#define BENCHLOG_MASKED_ROWS 1
#include <immintrin.h>
#endif

namespace benchlog::detail {

run_row_rules make_run_row_rules( std::vector< column_rule > columns )
{
   run_row_rules r;
   r.columns = std::move( columns );
   bool masked = r.columns.size() <= 128;
   for( std::size_t k = 0; k < r.columns.size() && masked; ++k ) {
      const std::uint64_t bit = std::uint64_t( 1 ) << ( k % 64 );
      switch( r.columns[ k ].kind ) {
         case value_kind::boolean:
            r.boolean[ k / 64 ] |= bit;
            r.no_point[ k / 64 ] |= bit;
            break;
         case value_kind::integer:
            r.no_point[ k / 64 ] |= bit;
            break;
         case value_kind::enum_index:
            r.enums[ k / 64 ] |= bit;
            r.no_point[ k / 64 ] |= bit;
            break;
         case value_kind::real:
            break;
         case value_kind::text:
         case value_kind::unknown:
            masked = false;   // text may hold ';' and ' '
            break;
      }
   }
#if defined( BENCHLOG_MASKED_ROWS )
   if( masked && __builtin_cpu_supports( "bmi2" ) && __builtin_cpu_supports( "popcnt" ) ) {
      r.masks = __builtin_cpu_supports( "avx512bw" ) ? run_row_rules::avx512 : run_row_rules::sse2;
   }
#else
   ( void )masked;
#endif
   return r;
}

#if defined( BENCHLOG_MASKED_ROWS )

namespace {

constexpr std::size_t max_words = 8;   // rows up to 512 bytes

// Bits [offset, offset + n) of a 128-bit column set, n <= 64.
inline std::uint64_t column_bits( const std::uint64_t ( &set )[ 2 ], std::size_t offset, std::size_t n ) noexcept
{
   std::uint64_t bits = 0;
   if( offset < 64 ) {
      bits = set[ 0 ] >> offset;
      if( offset != 0 ) {
         bits |= set[ 1 ] << ( 64 - offset );
      }
   }
   else if( offset < 128 ) {
      bits = set[ 1 ] >> ( offset - 64 );
   }
   return n >= 64 ? bits : bits & ( ( std::uint64_t( 1 ) << n ) - 1 );
}

inline std::uint64_t low_bits( unsigned n ) noexcept
{
   return n >= 64 ? ~std::uint64_t( 0 ) : ( std::uint64_t( 1 ) << n ) - 1;
}

// The row's bytes as masks, bit i of word w for byte 64 w + i; nothing past the
// row, and a word of zeros after it.
struct row_masks {
   std::uint64_t digit[ max_words + 1 ];
   std::uint64_t point[ max_words + 1 ];
   std::uint64_t semicolon[ max_words + 1 ];
   std::uint64_t space[ max_words + 1 ];
   std::uint64_t bit[ max_words + 1 ];   // '0' or '1'
   std::uint64_t one[ max_words + 1 ];   // '1'
};

#define BENCHLOG_MASK_TARGET "bmi,bmi2,popcnt"
#define BENCHLOG_AVX512_TARGET "avx512f,avx512bw,bmi,bmi2,popcnt"

inline void end_masks( row_masks& m, std::size_t words ) noexcept
{
   m.digit[ words ] = m.point[ words ] = m.semicolon[ words ] = m.space[ words ] = m.bit[ words ] = m.one[ words ] = 0;
}

// 64 bytes per word in one masked load each (bytes past the row read as 0, and
// a masked load does not fault on them).
__attribute__( ( target( BENCHLOG_AVX512_TARGET ) ) ) inline void fill_avx512( row_masks& m, const char* row, std::size_t size, std::size_t words ) noexcept
{
   const __m512i zero = _mm512_set1_epi8( '0' );
   for( std::size_t w = 0; w < words; ++w ) {
      const std::size_t left = size - 64 * w;
      const __mmask64 in_row = left >= 64 ? ~__mmask64( 0 ) : ( __mmask64( 1 ) << left ) - 1;
      const __m512i v = _mm512_maskz_loadu_epi8( in_row, row + 64 * w );
      const __m512i d = _mm512_sub_epi8( v, zero );
      m.digit[ w ] = _mm512_cmplt_epu8_mask( d, _mm512_set1_epi8( 10 ) );
      m.bit[ w ] = _mm512_cmplt_epu8_mask( d, _mm512_set1_epi8( 2 ) );
      m.one[ w ] = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( '1' ) );
      m.point[ w ] = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( '.' ) );
      m.semicolon[ w ] = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( ';' ) );
      m.space[ w ] = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( ' ' ) );
   }
   end_masks( m, words );
}

// 16 bytes per load; the caller checked that the last chunk is readable.
__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) inline void fill_sse2( row_masks& m, const char* row, std::size_t size, std::size_t words ) noexcept
{
   const __m128i zero = _mm_set1_epi8( '0' );
   const auto bits = []( __m128i x ) { return std::uint64_t( unsigned( _mm_movemask_epi8( x ) ) ); };
   for( std::size_t w = 0; w < words; ++w ) {
      std::uint64_t digit = 0, bit = 0, one = 0, point = 0, semicolon = 0, space = 0;
      for( unsigned i = 0; i < 64 && 64 * w + i < size; i += 16 ) {
         const __m128i v = _mm_loadu_si128( reinterpret_cast< const __m128i* >( row + 64 * w + i ) );
         const __m128i d = _mm_sub_epi8( v, zero );
         digit |= bits( _mm_cmpeq_epi8( _mm_min_epu8( d, _mm_set1_epi8( 9 ) ), d ) ) << i;
         bit |= bits( _mm_cmpeq_epi8( _mm_min_epu8( d, _mm_set1_epi8( 1 ) ), d ) ) << i;
         one |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( '1' ) ) ) << i;
         point |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( '.' ) ) ) << i;
         semicolon |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( ';' ) ) ) << i;
         space |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( ' ' ) ) ) << i;
      }
      const std::uint64_t in_row = low_bits( unsigned( size - 64 * w ) );
      m.digit[ w ] = digit & in_row;
      m.bit[ w ] = bit & in_row;
      m.one[ w ] = one & in_row;
      m.point[ w ] = point & in_row;
      m.semicolon[ w ] = semicolon & in_row;
      m.space[ w ] = space & in_row;
   }
   end_masks( m, words );
}

// The cell [start, stop) that the masks did not settle, checked exactly.
inline bool plain_cell( const char* row, std::size_t start, std::size_t stop, const column_rule& c ) noexcept
{
   const char* p = row + start;
   return plain_number( p, row + stop, c ) && p == row + stop;
}

// The checks, on the masks of the row's `words` words.
__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) inline bool check_row( const row_masks& m, std::size_t words, const char* row, std::size_t size, const run_row_rules& r ) noexcept
{
   const std::size_t columns = r.columns.size();
   std::size_t cells = 0;              // cells ended in the words before
   std::size_t last_stop = 0;          // the ';' of the last cell ended before this word
   std::uint64_t semicolon_carry = 0;  // a ';' as the last byte of the word before
   std::uint64_t space_carry = 1;      // a cell starts at byte 0
   std::uint64_t one_byte_bit = 0;     // the previous word's last byte starts a cell and is 0 or 1
   std::uint64_t one_byte_point = 0;   // ... and is '.'
   std::uint64_t point_before = 0;     // the last '.' or ';' before this word was a '.'
   for( std::size_t w = 0; w < words; ++w ) {
      const std::size_t base = 64 * w;
      const std::uint64_t semicolon = m.semicolon[ w ];
      const std::uint64_t space = m.space[ w ];
      const std::uint64_t point = m.point[ w ];
      // Every ';' followed by ' ', every ' ' after a ';': the cells are the spans between.
      if( space != ( ( semicolon << 1 ) | semicolon_carry ) ) {
         return false;
      }
      const std::uint64_t starts = ( space << 1 ) | space_carry;
      const std::uint64_t in_row = low_bits( unsigned( size - base ) );
      if( ( starts & in_row & semicolon ) != 0 ) {
         return false;   // an empty cell
      }
      const auto n = std::size_t( _mm_popcnt_u64( semicolon ) );
      if( cells + n > columns ) {
         return false;
      }
      // Sequence of the word's '.' and ';' in order: a '.' right after a '.' is a
      // second point in one cell; the one before each ';' says its cell has a point.
      const std::uint64_t marks = point | semicolon;
      const auto marked = unsigned( _mm_popcnt_u64( marks ) );
      const std::uint64_t is_point = _pext_u64( point, marks );
      const std::uint64_t after_point = ( is_point << 1 ) | point_before;
      if( ( is_point & after_point ) != 0 ) {
         return false;
      }
      const std::uint64_t has_point = _pext_u64( after_point, ~is_point & low_bits( marked ) );
      if( ( has_point & column_bits( r.no_point, cells, n ) ) != 0 ) {
         return false;
      }
      // A BOOLEAN cell is one byte, 0 or 1; no cell is a lone '.'.
      const std::uint64_t bit_cells = _pext_u64( ( ( starts & m.bit[ w ] ) << 1 ) | one_byte_bit, semicolon );
      if( ( column_bits( r.boolean, cells, n ) & ~bit_cells ) != 0 ) {
         return false;
      }
      if( ( semicolon & ( ( ( starts & point ) << 1 ) | one_byte_point ) ) != 0 ) {
         return false;
      }
      // Cells that start like DBL_MAX (1.797...).
      const std::uint64_t point_next = ( point >> 1 ) | ( m.point[ w + 1 ] << 63 );
      for( std::uint64_t ones = starts & m.one[ w ] & point_next; ones != 0; ones &= ones - 1 ) {
         const std::size_t at = base + std::size_t( __builtin_ctzll( ones ) );
         if( at + 5 <= size && std::memcmp( row + at, "1.797", 5 ) == 0 ) {
            return false;
         }
      }
      // Bytes that are no digit, point or separator (signs, exponents): their cells
      // exactly, as cell_check.hpp's scanner does.
      std::uint64_t other = in_row & ~( m.digit[ w ] | point | semicolon | space );
      while( other != 0 ) {
         const unsigned at = unsigned( __builtin_ctzll( other ) );
         const std::uint64_t ends_after = semicolon & ~low_bits( at );
         const std::uint64_t starts_before = space & low_bits( at );
         if( ends_after == 0 || ( starts_before == 0 && w != 0 ) ) {
            return false;   // a cell across two words: left to the cell-by-cell scanner
         }
         const std::size_t stop = base + std::size_t( __builtin_ctzll( ends_after ) );
         const std::size_t start = starts_before == 0 ? 0 : base + std::size_t( 64 - __builtin_clzll( starts_before ) );
         const std::size_t k = cells + std::size_t( _mm_popcnt_u64( semicolon & low_bits( at ) ) );
         if( !plain_cell( row, start, stop, r.columns[ k ] ) ) {
            return false;
         }
         other &= ~low_bits( unsigned( stop - base ) );
      }
      // ENUM cells one by one: bounds and length.
      for( std::uint64_t e = column_bits( r.enums, cells, n ); e != 0; e &= e - 1 ) {
         const unsigned j = unsigned( __builtin_ctzll( e ) );
         const std::size_t stop = base + std::size_t( __builtin_ctzll( _pdep_u64( std::uint64_t( 1 ) << j, semicolon ) ) );
         std::size_t start = 0;
         if( j > 0 ) {
            start = base + std::size_t( __builtin_ctzll( _pdep_u64( std::uint64_t( 1 ) << ( j - 1 ), semicolon ) ) ) + 2;
         }
         else if( cells > 0 ) {
            start = last_stop + 2;
         }
         if( !plain_cell( row, start, stop, r.columns[ cells + j ] ) ) {
            return false;
         }
      }
      cells += n;
      if( semicolon != 0 ) {
         last_stop = base + std::size_t( 63 - __builtin_clzll( semicolon ) );
      }
      if( marked != 0 ) {
         point_before = ( is_point >> ( marked - 1 ) ) & 1;
      }
      semicolon_carry = semicolon >> 63;
      space_carry = space >> 63;
      one_byte_bit = ( starts & m.bit[ w ] ) >> 63;
      one_byte_point = ( starts & point ) >> 63;
   }
   // Each ';' had its ' ', so a row that ends with ' ' ends with "; ".
   return semicolon_carry == 0 && cells == columns && ( m.space[ words - 1 ] >> ( ( size - 1 ) % 64 ) & 1 ) != 0;
}

__attribute__( ( target( BENCHLOG_AVX512_TARGET ) ) ) bool masked_row_avx512( const char* row, std::size_t size, const run_row_rules& r ) noexcept
{
   const std::size_t words = ( size + 63 ) / 64;
   row_masks m;
   fill_avx512( m, row, size, words );
   return check_row( m, words, row, size, r );
}

__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) bool masked_row_sse2( const char* row, std::size_t size, const run_row_rules& r ) noexcept
{
   const std::size_t words = ( size + 63 ) / 64;
   row_masks m;
   fill_sse2( m, row, size, words );
   return check_row( m, words, row, size, r );
}

}  // namespace

bool plain_run_row_masked( std::string_view line, const char* readable_end, const run_row_rules& rules ) noexcept
{
   const std::size_t size = line.size();
   if( rules.masks != run_row_rules::no_masks && size >= 2 && size <= 64 * max_words ) {
      // A row the masks refuse may still be plain (a sign or an exponent in a
      // cell across two words): the cell-by-cell scanner has the last word.
      if( rules.masks == run_row_rules::avx512 ) {
         return masked_row_avx512( line.data(), size, rules ) || plain_run_row( line, readable_end, rules.columns );
      }
      if( std::size_t( readable_end - line.data() ) >= ( size + 15 ) / 16 * 16 ) {
         return masked_row_sse2( line.data(), size, rules ) || plain_run_row( line, readable_end, rules.columns );
      }
   }
   return plain_run_row( line, readable_end, rules.columns );
}

#else

bool plain_run_row_masked( std::string_view line, const char* readable_end, const run_row_rules& rules ) noexcept
{
   return plain_run_row( line, readable_end, rules.columns );
}

#endif

}  // namespace benchlog::detail
