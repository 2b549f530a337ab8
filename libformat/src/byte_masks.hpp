// The bytes of a row as bit masks, for the whole-row checks of plain_rows.cpp
// (run rows) and plain_progress_rows.cpp (progress rows): x86-64 only, each
// function compiled for the instructions it needs and called only where the
// CPU has them (run_row_rules::masks).
#pragma once

#if defined( __x86_64__ ) && defined( __GNUC__ )
#define BENCHLOG_MASKED_ROWS 1

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <immintrin.h>

#include "cell_check.hpp"

#define BENCHLOG_MASK_TARGET "bmi,bmi2,popcnt"
#define BENCHLOG_AVX512_TARGET "avx512f,avx512bw,bmi,bmi2,popcnt"

namespace benchlog::detail::byte_mask {

constexpr std::size_t max_words = 8;   // rows up to 512 bytes

inline std::uint64_t low_bits( unsigned n ) noexcept
{
   return n >= 64 ? ~std::uint64_t( 0 ) : ( std::uint64_t( 1 ) << n ) - 1;
}

// The row's bytes as masks, bit i of word w for byte 64 w + i; nothing past the
// row, and a word of zeros after it.
struct byte_masks {
   std::uint64_t digit[ max_words + 1 ];
   std::uint64_t point[ max_words + 1 ];
   std::uint64_t semicolon[ max_words + 1 ];
   std::uint64_t separator[ max_words + 1 ];   // ' ' (after each ';') in a run row, ',' (after each value) in a progress row
   std::uint64_t bit[ max_words + 1 ];   // '0' or '1'
   std::uint64_t one[ max_words + 1 ];   // '1'
};

inline void end_masks( byte_masks& m, std::size_t words ) noexcept
{
   m.digit[ words ] = m.point[ words ] = m.semicolon[ words ] = m.separator[ words ] = m.bit[ words ] = m.one[ words ] = 0;
}

// 64 bytes per word in one masked load each (bytes past the row read as 0, and
// a masked load does not fault on them).
__attribute__( ( target( BENCHLOG_AVX512_TARGET ) ) ) inline void fill_avx512( byte_masks& m, const char* row, std::size_t size, std::size_t words, char separator ) noexcept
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
      m.separator[ w ] = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( separator ) );
   }
   end_masks( m, words );
}

// 16 bytes per load; the caller checked that the last chunk is readable.
__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) inline void fill_sse2( byte_masks& m, const char* row, std::size_t size, std::size_t words, char separator ) noexcept
{
   const __m128i zero = _mm_set1_epi8( '0' );
   const auto bits = []( __m128i x ) { return std::uint64_t( unsigned( _mm_movemask_epi8( x ) ) ); };
   for( std::size_t w = 0; w < words; ++w ) {
      std::uint64_t digit = 0, bit = 0, one = 0, point = 0, semicolon = 0, separated = 0;
      for( unsigned i = 0; i < 64 && 64 * w + i < size; i += 16 ) {
         const __m128i v = _mm_loadu_si128( reinterpret_cast< const __m128i* >( row + 64 * w + i ) );
         const __m128i d = _mm_sub_epi8( v, zero );
         digit |= bits( _mm_cmpeq_epi8( _mm_min_epu8( d, _mm_set1_epi8( 9 ) ), d ) ) << i;
         bit |= bits( _mm_cmpeq_epi8( _mm_min_epu8( d, _mm_set1_epi8( 1 ) ), d ) ) << i;
         one |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( '1' ) ) ) << i;
         point |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( '.' ) ) ) << i;
         semicolon |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( ';' ) ) ) << i;
         separated |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( separator ) ) ) << i;
      }
      const std::uint64_t in_row = low_bits( unsigned( size - 64 * w ) );
      m.digit[ w ] = digit & in_row;
      m.bit[ w ] = bit & in_row;
      m.one[ w ] = one & in_row;
      m.point[ w ] = point & in_row;
      m.semicolon[ w ] = semicolon & in_row;
      m.separator[ w ] = separated & in_row;
   }
   end_masks( m, words );
}

// Whether a cell of word w (its first bytes: `starts`) starts like DBL_MAX,
// 1.797..., which check_cell calls a sentinel; only cells that start "1." are compared.
inline bool starts_like_dbl_max( const byte_masks& m, std::size_t w, std::uint64_t starts, const char* row, std::size_t size ) noexcept
{
   const std::uint64_t point_next = ( m.point[ w ] >> 1 ) | ( m.point[ w + 1 ] << 63 );
   for( std::uint64_t ones = starts & m.one[ w ] & point_next; ones != 0; ones &= ones - 1 ) {
      const std::size_t at = 64 * w + std::size_t( __builtin_ctzll( ones ) );
      if( at + 5 <= size && std::memcmp( row + at, "1.797", 5 ) == 0 ) {
         return true;
      }
   }
   return false;
}

// The cell [start, stop) that the masks did not settle, checked exactly.
inline bool plain_cell( const char* row, std::size_t start, std::size_t stop, const column_rule& c ) noexcept
{
   const char* p = row + start;
   return plain_number( p, row + stop, c ) && p == row + stop;
}

}  // namespace benchlog::detail::byte_mask

#endif
