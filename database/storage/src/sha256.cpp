#include "sha256.hpp"

#include <algorithm>
#include <cstring>

#include "benchlog/storage.hpp"

#if defined( __x86_64__ ) && ( defined( __GNUC__ ) || defined( __clang__ ) )
#include <cpuid.h>
#include <immintrin.h>
#define BENCHLOG_SHA_NI 1
#endif

namespace benchlog::storage::detail {

namespace {

constexpr std::uint32_t k[ 64 ] = {
   0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
   0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
   0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
   0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
   0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
   0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
   0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
   0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
};

inline std::uint32_t rotr( std::uint32_t x, int n ) noexcept
{
   return ( x >> n ) | ( x << ( 32 - n ) );
}

void blocks_portable( std::uint32_t* state, const std::uint8_t* p, std::size_t count ) noexcept
{
   std::uint32_t w[ 64 ];
   for( ; count > 0; --count, p += 64 ) {
      for( int t = 0; t < 16; ++t ) {
         w[ t ] = std::uint32_t( p[ 4 * t ] ) << 24 | std::uint32_t( p[ 4 * t + 1 ] ) << 16 | std::uint32_t( p[ 4 * t + 2 ] ) << 8 | std::uint32_t( p[ 4 * t + 3 ] );
      }
      for( int t = 16; t < 64; ++t ) {
         const std::uint32_t s0 = rotr( w[ t - 15 ], 7 ) ^ rotr( w[ t - 15 ], 18 ) ^ ( w[ t - 15 ] >> 3 );
         const std::uint32_t s1 = rotr( w[ t - 2 ], 17 ) ^ rotr( w[ t - 2 ], 19 ) ^ ( w[ t - 2 ] >> 10 );
         w[ t ] = w[ t - 16 ] + s0 + w[ t - 7 ] + s1;
      }
      std::uint32_t a = state[ 0 ], b = state[ 1 ], c = state[ 2 ], d = state[ 3 ];
      std::uint32_t e = state[ 4 ], f = state[ 5 ], g = state[ 6 ], h = state[ 7 ];
      for( int t = 0; t < 64; ++t ) {
         const std::uint32_t t1 = h + ( rotr( e, 6 ) ^ rotr( e, 11 ) ^ rotr( e, 25 ) ) + ( ( e & f ) ^ ( ~e & g ) ) + k[ t ] + w[ t ];
         const std::uint32_t t2 = ( rotr( a, 2 ) ^ rotr( a, 13 ) ^ rotr( a, 22 ) ) + ( ( a & b ) ^ ( a & c ) ^ ( b & c ) );
         h = g;
         g = f;
         f = e;
         e = d + t1;
         d = c;
         c = b;
         b = a;
         a = t1 + t2;
      }
      state[ 0 ] += a;
      state[ 1 ] += b;
      state[ 2 ] += c;
      state[ 3 ] += d;
      state[ 4 ] += e;
      state[ 5 ] += f;
      state[ 6 ] += g;
      state[ 7 ] += h;
   }
}

#ifdef BENCHLOG_SHA_NI
// The SHA extensions keep the state as two vectors ABEF and CDGH and do two
// rounds per instruction; the message schedule takes four words at a time.
__attribute__( ( target( "sha,sse4.1,ssse3" ) ) ) void blocks_sha_ni( std::uint32_t* state, const std::uint8_t* p, std::size_t count ) noexcept
{
   const __m128i byte_swap = _mm_set_epi64x( 0x0c0d0e0f08090a0bULL, 0x0405060700010203ULL );
   __m128i dcba = _mm_loadu_si128( reinterpret_cast< const __m128i* >( state ) );
   __m128i hgfe = _mm_loadu_si128( reinterpret_cast< const __m128i* >( state + 4 ) );
   const __m128i cdab = _mm_shuffle_epi32( dcba, 0xB1 );
   const __m128i efgh = _mm_shuffle_epi32( hgfe, 0x1B );
   __m128i abef = _mm_alignr_epi8( cdab, efgh, 8 );
   __m128i cdgh = _mm_blend_epi16( efgh, cdab, 0xF0 );
   for( ; count > 0; --count, p += 64 ) {
      const __m128i abef_saved = abef;
      const __m128i cdgh_saved = cdgh;
      __m128i m[ 4 ];
      for( int i = 0; i < 4; ++i ) {
         m[ i ] = _mm_shuffle_epi8( _mm_loadu_si128( reinterpret_cast< const __m128i* >( p + 16 * i ) ), byte_swap );
      }
      for( int i = 0; i < 16; ++i ) {
         __m128i w;
         if( i < 4 ) {
            w = m[ i ];
         }
         else {
            // m[i % 4] holds words 4(i-4)..; build words 4i.. from the last four groups.
            const __m128i w16 = m[ i % 4 ];
            const __m128i w12 = m[ ( i + 1 ) % 4 ];
            const __m128i w8 = m[ ( i + 2 ) % 4 ];
            const __m128i w4 = m[ ( i + 3 ) % 4 ];
            w = _mm_sha256msg2_epu32( _mm_add_epi32( _mm_sha256msg1_epu32( w16, w12 ), _mm_alignr_epi8( w4, w8, 4 ) ), w4 );
            m[ i % 4 ] = w;
         }
         __m128i msg = _mm_add_epi32( w, _mm_loadu_si128( reinterpret_cast< const __m128i* >( k + 4 * i ) ) );
         cdgh = _mm_sha256rnds2_epu32( cdgh, abef, msg );
         msg = _mm_shuffle_epi32( msg, 0x0E );
         abef = _mm_sha256rnds2_epu32( abef, cdgh, msg );
      }
      abef = _mm_add_epi32( abef, abef_saved );
      cdgh = _mm_add_epi32( cdgh, cdgh_saved );
   }
   const __m128i feba = _mm_shuffle_epi32( abef, 0x1B );
   const __m128i dchg = _mm_shuffle_epi32( cdgh, 0xB1 );
   dcba = _mm_blend_epi16( feba, dchg, 0xF0 );
   hgfe = _mm_alignr_epi8( dchg, feba, 8 );
   _mm_storeu_si128( reinterpret_cast< __m128i* >( state ), dcba );
   _mm_storeu_si128( reinterpret_cast< __m128i* >( state + 4 ), hgfe );
}

// CPUID: leaf 7 EBX bit 29 (SHA), leaf 1 ECX bit 19 (SSE4.1), SSSE3 (bit 9) for the byte shuffle.
bool have_sha_ni() noexcept
{
   static const bool yes = [] {
      unsigned a = 0, b = 0, c = 0, d = 0;
      if( __get_cpuid( 1, &a, &b, &c, &d ) == 0 || ( c & ( 1u << 19 ) ) == 0 || ( c & ( 1u << 9 ) ) == 0 ) {
         return false;
      }
      if( __get_cpuid_count( 7, 0, &a, &b, &c, &d ) == 0 ) {
         return false;
      }
      return ( b & ( 1u << 29 ) ) != 0;
   }();
   return yes;
}
#endif

}  // namespace

sha256::sha256() noexcept : m_state{ 0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19 } {}

void sha256::blocks( const std::uint8_t* p, std::size_t count ) noexcept
{
#ifdef BENCHLOG_SHA_NI
   if( have_sha_ni() ) {
      blocks_sha_ni( m_state.data(), p, count );
      return;
   }
#endif
   blocks_portable( m_state.data(), p, count );
}

void sha256::update( const void* data, std::size_t size ) noexcept
{
   const auto* p = static_cast< const std::uint8_t* >( data );
   m_length += size;
   if( m_buffered > 0 ) {
      const std::size_t take = std::min( size, 64 - m_buffered );
      std::memcpy( m_buffer.data() + m_buffered, p, take );
      m_buffered += take;
      p += take;
      size -= take;
      if( m_buffered < 64 ) {
         return;
      }
      blocks( m_buffer.data(), 1 );
      m_buffered = 0;
   }
   if( size >= 64 ) {
      blocks( p, size / 64 );
      p += size / 64 * 64;
      size %= 64;
   }
   std::memcpy( m_buffer.data(), p, size );
   m_buffered = size;
}

std::array< std::uint8_t, 32 > sha256::finish() noexcept
{
   const std::uint64_t bits = m_length * 8;
   const std::uint8_t pad = 0x80;
   update( &pad, 1 );
   const std::uint8_t zero = 0;
   while( m_buffered != 56 ) {
      update( &zero, 1 );
   }
   std::uint8_t length[ 8 ];
   for( int i = 0; i < 8; ++i ) {
      length[ i ] = std::uint8_t( bits >> ( 56 - 8 * i ) );
   }
   update( length, 8 );
   std::array< std::uint8_t, 32 > out;
   for( int i = 0; i < 8; ++i ) {
      for( int j = 0; j < 4; ++j ) {
         out[ 4 * i + j ] = std::uint8_t( m_state[ i ] >> ( 24 - 8 * j ) );
      }
   }
   return out;
}

std::string sha256::finish_hex()
{
   static constexpr char digits[] = "0123456789abcdef";
   std::string out;
   for( const std::uint8_t b : finish() ) {
      out += digits[ b >> 4 ];
      out += digits[ b & 15 ];
   }
   return out;
}

}  // namespace benchlog::storage::detail

namespace benchlog::storage {

std::string sha256_hex( std::string_view bytes )
{
   detail::sha256 h;
   h.update( bytes );
   return h.finish_hex();
}

}  // namespace benchlog::storage
