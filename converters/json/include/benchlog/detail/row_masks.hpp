// Bit masks of a row's separators and non-digit bytes, 64 bytes a word, built
// with SSE2 (baseline x86-64; a byte loop elsewhere): the row scan then finds
// each cell's end with a count of trailing zeros and its number class from
// the few bytes that are not digits, instead of looking at every byte. The
// row is copied to a zero-padded buffer first, so no load reads past it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined( __SSE2__ )
#include <emmintrin.h>
#endif

namespace benchlog::detail {

// Where a row is cut: a run row at each "; ", a progress row at each ',' and ';'.
enum class cut_kind : unsigned char { run, progress };

class row_masks {
public:
   // The masks of the n bytes at p; bits past n: no cut, not a digit.
   template< cut_kind kind >
   void build( const char* p, std::size_t n )
   {
      m_words = ( n + 63 ) / 64;
      if( m_cut.size() < m_words + 1 ) {
         m_cut.resize( m_words + 1 );
         m_other.resize( m_words + 1 );
         m_copy.resize( ( m_words + 1 ) * 64 );
      }
      char* const copy = m_copy.data();
      std::memcpy( copy, p, n );
      std::memset( copy + n, 0, 64 );
      for( std::size_t w = 0; w < m_words; ++w ) {
         block< kind >( copy + w * 64, m_cut[ w ], m_other[ w ] );
      }
      m_cut[ m_words ] = 0;
      m_other[ m_words ] = ~std::uint64_t( 0 );
   }

   std::size_t words() const noexcept { return m_words; }
   std::uint64_t cut_word( std::size_t w ) const noexcept { return m_cut[ w ]; }

   // Bit k: byte s + k is not a digit, for k < len (s < n, len <= 56: one
   // unaligned load of the little-endian bit array).
   std::uint64_t other_bits( std::size_t s, std::size_t len ) const noexcept
   {
      std::uint64_t bits;
      std::memcpy( &bits, reinterpret_cast< const unsigned char* >( m_other.data() ) + ( s >> 3 ), 8 );
      return ( bits >> ( s & 7 ) ) & ( ( std::uint64_t( 1 ) << len ) - 1 );
   }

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
   // 64 bytes at q (and q[64] for a "; " at byte 63): the cut and the not-a-digit bits.
   template< cut_kind kind >
   static void block( const char* q, std::uint64_t& cut, std::uint64_t& other ) noexcept
   {
      std::uint64_t cuts = 0;
      std::uint64_t digits = 0;
#if defined( __SSE2__ )
      const __m128i zeros = _mm_set1_epi8( '0' );
      const __m128i nines = _mm_set1_epi8( 9 );
#pragma GCC unroll 4
      for( unsigned j = 0; j < 4; ++j ) {
         const __m128i a = _mm_loadu_si128( reinterpret_cast< const __m128i* >( q + 16 * j ) );
         __m128i c;
         if constexpr( kind == cut_kind::run ) {
            const __m128i next = _mm_loadu_si128( reinterpret_cast< const __m128i* >( q + 16 * j + 1 ) );
            c = _mm_and_si128( _mm_cmpeq_epi8( a, _mm_set1_epi8( ';' ) ), _mm_cmpeq_epi8( next, _mm_set1_epi8( ' ' ) ) );
         }
         else {
            c = _mm_or_si128( _mm_cmpeq_epi8( a, _mm_set1_epi8( ';' ) ), _mm_cmpeq_epi8( a, _mm_set1_epi8( ',' ) ) );
         }
         // A digit d - '0' is at most 9 as an unsigned byte.
         const __m128i d = _mm_sub_epi8( a, zeros );
         cuts |= std::uint64_t( unsigned( _mm_movemask_epi8( c ) ) ) << ( 16 * j );
         digits |= std::uint64_t( unsigned( _mm_movemask_epi8( _mm_cmpeq_epi8( _mm_min_epu8( d, nines ), d ) ) ) ) << ( 16 * j );
      }
#else
      for( unsigned j = 0; j < 64; ++j ) {
         const char x = q[ j ];
         const bool c = kind == cut_kind::run ? x == ';' && q[ j + 1 ] == ' ' : x == ';' || x == ',';
         cuts |= std::uint64_t( c ) << j;
         digits |= std::uint64_t( static_cast< unsigned char >( x - '0' ) < 10 ) << j;
      }
#endif
      cut = cuts;
      other = ~digits;
   }

   std::vector< std::uint64_t > m_cut;
   std::vector< std::uint64_t > m_other;
   std::vector< char > m_copy;   // the row and 64 zero bytes
   std::size_t m_words = 0;
};

}  // namespace benchlog::detail
