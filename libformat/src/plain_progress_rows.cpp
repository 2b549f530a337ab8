#include <cstring>

#include "plain_rows.hpp"
#include "benchlog/detail/byte_masks.hpp"

namespace benchlog::detail {

progress_row_rules make_progress_row_rules( std::vector< column_rule > columns, std::size_t time_column )
{
   progress_row_rules r;
   r.columns = std::move( columns );
   r.time_column = time_column;
   const std::size_t p = r.columns.size();
   bool masked = p >= 1 && p <= 63;
   for( const auto& c : r.columns ) {
      masked = masked && ( c.kind == value_kind::real || c.kind == value_kind::integer || c.kind == value_kind::boolean );
   }
   if( !masked ) {
      return r;
   }
   r.no_point.assign( p, 0 );
   r.boolean.assign( p, 0 );
   r.time.assign( p, 0 );
   for( std::size_t first = 0; first < p; ++first ) {
      for( std::size_t j = 0; j < 64; ++j ) {
         const std::size_t k = ( first + j ) % p;
         const std::uint64_t bit = std::uint64_t( 1 ) << j;
         r.no_point[ first ] |= r.columns[ k ].kind != value_kind::real ? bit : 0;
         r.boolean[ first ] |= r.columns[ k ].kind == value_kind::boolean ? bit : 0;
         r.time[ first ] |= k == time_column ? bit : 0;
      }
   }
   r.sample_end.assign( p + 1, 0 );
   for( std::size_t commas = 0; commas <= p; ++commas ) {
      for( std::size_t t = 0; t < 64; ++t ) {
         r.sample_end[ commas ] |= ( commas + t + 1 ) % ( p + 1 ) == 0 ? std::uint64_t( 1 ) << t : 0;
      }
   }
   r.masks = row_masks_of_this_cpu();
   return r;
}

#if defined( BENCHLOG_MASKED_ROWS )

namespace {

using namespace byte_mask;

// A progress row "v,...,v,;v,...,v,;": commas end the values, a ';' follows
// every P-th comma, and the checks of plain_rows.cpp's run rows apply to the values.
__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) inline bool check_progress_row( const byte_masks& m, std::size_t words, const char* row, std::size_t size, const progress_row_rules& r, std::string_view* times, std::size_t max_times ) noexcept
{
   const std::size_t p = r.columns.size();
   std::size_t commas_in_sample = 0;   // at the start of the word, 0 to P
   std::size_t samples = 0;
   std::size_t time_values = 0;
   std::size_t last_mark = 0;          // the last ',' or ';' before this word
   std::uint64_t comma_carry = 0;      // the word before ended with ','
   std::uint64_t start_carry = 1;      // a value starts at byte 0
   std::uint64_t point_before = 0;     // the last '.' or ',' before this word was a '.'
   std::uint64_t one_byte_bit = 0;     // the word before ended with a value's first byte, 0 or 1
   std::uint64_t one_byte_point = 0;   // ... with '.'
   for( std::size_t w = 0; w < words; ++w ) {
      const std::size_t base = 64 * w;
      const std::uint64_t comma = m.words[ w ].separator;
      const std::uint64_t semicolon = m.words[ w ].semicolon;
      const std::uint64_t point = m.words[ w ].point;
      const std::uint64_t in_row = low_bits( unsigned( size - base ) );
      if( ( semicolon & ~( ( comma << 1 ) | comma_carry ) ) != 0 ) {
         return false;   // a ';' not right after ','
      }
      const std::uint64_t marks = comma | semicolon;
      const std::uint64_t starts = ( ( marks << 1 ) | start_carry ) & in_row & ~semicolon;
      if( ( starts & comma ) != 0 ) {
         return false;   // an empty value
      }
      // The ',' and ';' in order: P commas, then ';'.
      const auto marked = unsigned( _mm_popcnt_u64( marks ) );
      if( _pext_u64( semicolon, marks ) != ( r.sample_end[ commas_in_sample ] & low_bits( marked ) ) ) {
         return false;
      }
      samples += std::size_t( _mm_popcnt_u64( semicolon ) );
      if( samples > max_times ) {
         return false;
      }
      const std::size_t first = commas_in_sample % p;   // the column of the word's first value
      const auto n = unsigned( _mm_popcnt_u64( comma ) );
      // Points: at most one per value, none in an INTEGER or BOOLEAN value.
      const std::uint64_t point_marks = point | comma;
      const auto point_marked = unsigned( _mm_popcnt_u64( point_marks ) );
      const std::uint64_t is_point = _pext_u64( point, point_marks );
      const std::uint64_t after_point = ( is_point << 1 ) | point_before;
      if( ( is_point & after_point ) != 0 ) {
         return false;
      }
      const std::uint64_t has_point = _pext_u64( after_point, ~is_point & low_bits( point_marked ) );
      if( ( has_point & r.no_point[ first ] & low_bits( n ) ) != 0 ) {
         return false;
      }
      // A BOOLEAN value is one byte, 0 or 1; no value is a lone '.'.
      const std::uint64_t bit_values = _pext_u64( ( ( starts & m.words[ w ].bit ) << 1 ) | one_byte_bit, comma );
      if( ( r.boolean[ first ] & low_bits( n ) & ~bit_values ) != 0 ) {
         return false;
      }
      if( ( comma & ( ( ( starts & point ) << 1 ) | one_byte_point ) ) != 0 ) {
         return false;
      }
      if( starts_like_dbl_max( m, w, starts, row, size ) ) {
         return false;
      }
      // Signs, exponents and anything else: those values exactly.
      std::uint64_t other = in_row & ~( m.words[ w ].digit | point | marks );
      while( other != 0 ) {
         const unsigned at = unsigned( __builtin_ctzll( other ) );
         const std::uint64_t ends_after = comma & ~low_bits( at );
         const std::uint64_t marks_before = marks & low_bits( at );
         if( ends_after == 0 || ( marks_before == 0 && w != 0 ) ) {
            return false;   // a value across two words: left to the value-by-value scanner
         }
         const std::size_t stop = base + std::size_t( __builtin_ctzll( ends_after ) );
         const std::size_t start = marks_before == 0 ? 0 : base + std::size_t( 64 - __builtin_clzll( marks_before ) );
         const std::size_t k = ( first + std::size_t( _mm_popcnt_u64( comma & low_bits( at ) ) ) ) % p;
         if( !plain_cell( row, start, stop, r.columns[ k ] ) ) {
            return false;
         }
         other &= ~low_bits( unsigned( stop - base ) );
      }
      // The time values of one row all differ (the database keeps one sample per time).
      if( r.time_column < p ) {
         for( std::uint64_t t = r.time[ first ] & low_bits( n ); t != 0; t &= t - 1 ) {
            const unsigned j = unsigned( __builtin_ctzll( t ) );
            const std::size_t stop = base + std::size_t( __builtin_ctzll( _pdep_u64( std::uint64_t( 1 ) << j, comma ) ) );
            const std::uint64_t before = marks & low_bits( unsigned( stop - base ) );
            const std::size_t start = before != 0 ? base + std::size_t( 64 - __builtin_clzll( before ) ) : ( w == 0 ? 0 : last_mark + 1 );
            const std::string_view value( row + start, stop - start );
            if( time_values == max_times ) {
               return false;
            }
            for( std::size_t i = 0; i < time_values; ++i ) {
               if( times[ i ] == value ) {
                  return false;
               }
            }
            times[ time_values++ ] = value;
         }
      }
      commas_in_sample = ( commas_in_sample + marked ) % ( p + 1 );
      if( marks != 0 ) {
         last_mark = base + std::size_t( 63 - __builtin_clzll( marks ) );
      }
      if( point_marked != 0 ) {
         point_before = ( is_point >> ( point_marked - 1 ) ) & 1;
      }
      comma_carry = comma >> 63;
      start_carry = marks >> 63;
      one_byte_bit = ( starts & m.words[ w ].bit ) >> 63;
      one_byte_point = ( starts & point ) >> 63;
   }
   return commas_in_sample == 0 && samples > 0 && row[ size - 1 ] == ';';
}

__attribute__( ( target( BENCHLOG_AVX512_TARGET ) ) ) bool masked_progress_row_avx512( const char* row, std::size_t size, const progress_row_rules& r, std::string_view* times, std::size_t max_times ) noexcept
{
   const std::size_t words = ( size + 63 ) / 64;
   byte_masks m;
   fill_avx512( m, row, size, words, ',' );
   return check_progress_row( m, words, row, size, r, times, max_times );
}

__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) bool masked_progress_row_sse2( const char* row, std::size_t size, const progress_row_rules& r, std::string_view* times, std::size_t max_times ) noexcept
{
   const std::size_t words = ( size + 63 ) / 64;
   byte_masks m;
   fill_sse2( m, row, size, words, ',' );
   return check_progress_row( m, words, row, size, r, times, max_times );
}

}  // namespace

bool plain_progress_row_masked( std::string_view line, const char* readable_end, const progress_row_rules& rules, std::string_view* times, std::size_t max_times ) noexcept
{
   const std::size_t size = line.size();
   if( rules.masks != row_masks_with::none && size >= 1 && size <= 64 * max_words ) {
      // A row the masks refuse may still be plain (a sign or an exponent in a
      // value across two words): the value-by-value scanner has the last word.
      if( rules.masks == row_masks_with::avx512 ) {
         return masked_progress_row_avx512( line.data(), size, rules, times, max_times ) || plain_progress_row( line, readable_end, rules.columns, rules.time_column, times, max_times );
      }
      if( std::size_t( readable_end - line.data() ) >= ( size + 15 ) / 16 * 16 ) {
         return masked_progress_row_sse2( line.data(), size, rules, times, max_times ) || plain_progress_row( line, readable_end, rules.columns, rules.time_column, times, max_times );
      }
   }
   return plain_progress_row( line, readable_end, rules.columns, rules.time_column, times, max_times );
}

#else

bool plain_progress_row_masked( std::string_view line, const char* readable_end, const progress_row_rules& rules, std::string_view* times, std::size_t max_times ) noexcept
{
   return plain_progress_row( line, readable_end, rules.columns, rules.time_column, times, max_times );
}

#endif

}  // namespace benchlog::detail
