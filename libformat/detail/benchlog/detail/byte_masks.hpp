// The bytes of a row as bit masks, bit i of a word for byte i of its 64: the one
// place that classifies a row's bytes, for the validator's whole-row checks
// (libformat/src/plain_rows.cpp, plain_progress_rows.cpp) and the converters'
// cells (row_scan.hpp). SSE2 (baseline x86-64; a byte loop elsewhere) 16 bytes at
// a time, or AVX-512 64 at a time in functions compiled for it and called only
// where the CPU has it (plain_rows.hpp, row_masks_of_this_cpu).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined( __SSE2__ )
#include <emmintrin.h>
#endif

// Inlined into the row loops: a call per cell costs more than the check.
#if defined( __GNUC__ )
#define BENCHLOG_ALWAYS_INLINE inline __attribute__( ( always_inline ) )
#else
#define BENCHLOG_ALWAYS_INLINE inline
#endif

#if defined( __x86_64__ ) && defined( __GNUC__ )
#define BENCHLOG_MASKED_ROWS 1
#include <immintrin.h>
#define BENCHLOG_MASK_TARGET "bmi,bmi2,popcnt"
#define BENCHLOG_AVX512_TARGET "avx512f,avx512bw,bmi,bmi2,popcnt"
#endif

namespace benchlog::detail::byte_mask {

// The classes a mask may hold, as bits of `Which` (a caller builds only those it reads).
enum : unsigned {
   digit_bytes = 1u << 0,       // '0' to '9'
   point_bytes = 1u << 1,       // '.'
   semicolon_bytes = 1u << 2,   // ';'
   separator_bytes = 1u << 3,   // the caller's separator: ' ' in a run row, ',' in a progress row
   bit_bytes = 1u << 4,         // '0' or '1'
   one_bytes = 1u << 5,         // '1'
   all_bytes = ( 1u << 6 ) - 1,
   // Where the converters cut a row, into `cut` (row_scan.hpp):
   semicolon_then_separator = 1u << 6,   // a ';' followed by the separator (reads a 17th byte)
   semicolon_or_separator = 1u << 7
};

// The classes of 64 bytes; `word m{}` starts them at 0 (a plain `word` is not
// initialized: byte_masks has nine of them per row).
struct word {
   std::uint64_t digit, point, semicolon, separator, bit, one, cut;
};

inline std::uint64_t low_bits( unsigned n ) noexcept
{
   return n >= 64 ? ~std::uint64_t( 0 ) : ( std::uint64_t( 1 ) << n ) - 1;
}

// Adds the 16 bytes at q (all readable, and q[16] for semicolon_then_separator)
// as bits shift .. shift + 15 of m.
template< unsigned Which >
BENCHLOG_ALWAYS_INLINE void add_16( word& m, const char* q, unsigned shift, char separator ) noexcept
{
#if defined( __SSE2__ )
   const __m128i v = _mm_loadu_si128( reinterpret_cast< const __m128i* >( q ) );
   const auto bits = [ shift ]( __m128i x ) { return std::uint64_t( unsigned( _mm_movemask_epi8( x ) ) ) << shift; };
   // A digit d - '0' is at most 9 as an unsigned byte, a '0' or '1' at most 1.
   const __m128i d = _mm_sub_epi8( v, _mm_set1_epi8( '0' ) );
   if constexpr( ( Which & digit_bytes ) != 0 ) {
      m.digit |= bits( _mm_cmpeq_epi8( _mm_min_epu8( d, _mm_set1_epi8( 9 ) ), d ) );
   }
   if constexpr( ( Which & bit_bytes ) != 0 ) {
      m.bit |= bits( _mm_cmpeq_epi8( _mm_min_epu8( d, _mm_set1_epi8( 1 ) ), d ) );
   }
   if constexpr( ( Which & one_bytes ) != 0 ) {
      m.one |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( '1' ) ) );
   }
   if constexpr( ( Which & point_bytes ) != 0 ) {
      m.point |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( '.' ) ) );
   }
   if constexpr( ( Which & semicolon_bytes ) != 0 ) {
      m.semicolon |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( ';' ) ) );
   }
   if constexpr( ( Which & separator_bytes ) != 0 ) {
      m.separator |= bits( _mm_cmpeq_epi8( v, _mm_set1_epi8( separator ) ) );
   }
   if constexpr( ( Which & semicolon_then_separator ) != 0 ) {
      const __m128i next = _mm_loadu_si128( reinterpret_cast< const __m128i* >( q + 1 ) );
      m.cut |= bits( _mm_and_si128( _mm_cmpeq_epi8( v, _mm_set1_epi8( ';' ) ), _mm_cmpeq_epi8( next, _mm_set1_epi8( separator ) ) ) );
   }
   if constexpr( ( Which & semicolon_or_separator ) != 0 ) {
      m.cut |= bits( _mm_or_si128( _mm_cmpeq_epi8( v, _mm_set1_epi8( ';' ) ), _mm_cmpeq_epi8( v, _mm_set1_epi8( separator ) ) ) );
   }
#else
   for( unsigned j = 0; j < 16; ++j ) {
      const char x = q[ j ];
      const std::uint64_t at = std::uint64_t( 1 ) << ( shift + j );
      const auto d = static_cast< unsigned char >( x - '0' );
      m.digit |= ( Which & digit_bytes ) != 0 && d < 10 ? at : 0;
      m.bit |= ( Which & bit_bytes ) != 0 && d < 2 ? at : 0;
      m.one |= ( Which & one_bytes ) != 0 && x == '1' ? at : 0;
      m.point |= ( Which & point_bytes ) != 0 && x == '.' ? at : 0;
      m.semicolon |= ( Which & semicolon_bytes ) != 0 && x == ';' ? at : 0;
      m.separator |= ( Which & separator_bytes ) != 0 && x == separator ? at : 0;
      m.cut |= ( Which & semicolon_then_separator ) != 0 && x == ';' && q[ j + 1 ] == separator ? at : 0;
      m.cut |= ( Which & semicolon_or_separator ) != 0 && ( x == ';' || x == separator ) ? at : 0;
   }
#endif
}

// The 64 bytes at q (all readable).
template< unsigned Which >
BENCHLOG_ALWAYS_INLINE word word_of_64( const char* q, char separator ) noexcept
{
   word m{};
#pragma GCC unroll 4
   for( unsigned j = 0; j < 4; ++j ) {
      add_16< Which >( m, q + 16 * j, 16 * j, separator );
   }
   return m;
}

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

// The end of the run of digits at p: eight bytes at a time while they are in
// [p, end) (a byte is a digit when its high nibble is 3 and adding 6 keeps it so).
BENCHLOG_ALWAYS_INLINE const char* skip_digits( const char* p, const char* end ) noexcept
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

#if defined( BENCHLOG_MASKED_ROWS )

// The validator's rows: up to 512 bytes, every class, a word of zeros after the row.
constexpr std::size_t max_words = 8;

struct byte_masks {
   word words[ max_words + 1 ];
};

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
      word& o = m.words[ w ];
      o.digit = _mm512_cmplt_epu8_mask( d, _mm512_set1_epi8( 10 ) );
      o.bit = _mm512_cmplt_epu8_mask( d, _mm512_set1_epi8( 2 ) );
      o.one = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( '1' ) );
      o.point = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( '.' ) );
      o.semicolon = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( ';' ) );
      o.separator = _mm512_cmpeq_epi8_mask( v, _mm512_set1_epi8( separator ) );
   }
   m.words[ words ] = word{};
}

// 16 bytes per load; the caller checked that the last chunk is readable.
__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) inline void fill_sse2( byte_masks& m, const char* row, std::size_t size, std::size_t words, char separator ) noexcept
{
   for( std::size_t w = 0; w < words; ++w ) {
      word o{};
      for( unsigned i = 0; i < 64 && 64 * w + i < size; i += 16 ) {
         add_16< all_bytes >( o, row + 64 * w + i, i, separator );
      }
      const std::uint64_t in_row = low_bits( unsigned( size - 64 * w ) );
      o.digit &= in_row;
      o.bit &= in_row;
      o.one &= in_row;
      o.point &= in_row;
      o.semicolon &= in_row;
      o.separator &= in_row;
      m.words[ w ] = o;
   }
   m.words[ words ] = word{};
}

// Whether a cell of word w (its first bytes: `starts`) starts like DBL_MAX,
// 1.797..., which check_cell calls a sentinel; only cells that start "1." are compared.
inline bool starts_like_dbl_max( const byte_masks& m, std::size_t w, std::uint64_t starts, const char* row, std::size_t size ) noexcept
{
   const std::uint64_t point_next = ( m.words[ w ].point >> 1 ) | ( m.words[ w + 1 ].point << 63 );
   for( std::uint64_t ones = starts & m.words[ w ].one & point_next; ones != 0; ones &= ones - 1 ) {
      const std::size_t at = 64 * w + std::size_t( __builtin_ctzll( ones ) );
      if( at + 5 <= size && std::memcmp( row + at, "1.797", 5 ) == 0 ) {
         return true;
      }
   }
   return false;
}

#endif

}  // namespace benchlog::detail::byte_mask
