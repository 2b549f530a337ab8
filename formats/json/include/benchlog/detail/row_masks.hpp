// Bit masks of a row's separators and of its other bytes that are not digits,
// 64 bytes a word, built with SSE2 (baseline x86-64; a byte loop elsewhere):
// the row scan then visits only these bytes, one count of trailing zeros
// each, and decides a cell's number class from the few odd bytes in it
// instead of looking at every byte. No load reads past the memory the caller
// says is readable.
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
   std::vector< std::uint64_t > m_odd;
   std::size_t m_words = 0;
};

// The '\n' bytes among the 64 at p (all readable): a scan that skips many
// lines counts them a block at a time instead of a memchr per line.
inline unsigned line_ends_in_block( const char* p ) noexcept
{
#if defined( __SSE2__ )
   const __m128i nl = _mm_set1_epi8( '\n' );
   __m128i sum = _mm_setzero_si128();   // each byte lane counts up to 4 ends, as 0 - count
#pragma GCC unroll 4
   for( unsigned j = 0; j < 4; ++j ) {
      sum = _mm_add_epi8( sum, _mm_cmpeq_epi8( _mm_loadu_si128( reinterpret_cast< const __m128i* >( p + 16 * j ) ), nl ) );
   }
   const __m128i counts = _mm_sad_epu8( _mm_sub_epi8( _mm_setzero_si128(), sum ), _mm_setzero_si128() );
   return unsigned( _mm_cvtsi128_si32( counts ) ) + unsigned( _mm_cvtsi128_si32( _mm_unpackhi_epi64( counts, counts ) ) );
#else
   unsigned n = 0;
   for( unsigned j = 0; j < 64; ++j ) {
      n += p[ j ] == '\n' ? 1u : 0u;
   }
   return n;
#endif
}

}  // namespace benchlog::detail
