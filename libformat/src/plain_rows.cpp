#include "plain_rows.hpp"

#include <cstring>

#include "benchlog/detail/byte_masks.hpp"

namespace benchlog::detail {

row_masks_with row_masks_of_this_cpu() noexcept
{
#if defined( BENCHLOG_MASKED_ROWS )
   if( __builtin_cpu_supports( "bmi2" ) && __builtin_cpu_supports( "popcnt" ) ) {
      return __builtin_cpu_supports( "avx512bw" ) ? row_masks_with::avx512 : row_masks_with::sse2;
   }
#endif
   return row_masks_with::none;
}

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
   r.masks = masked ? row_masks_of_this_cpu() : row_masks_with::none;
   return r;
}

#if defined( BENCHLOG_MASKED_ROWS )

namespace {

using namespace byte_mask;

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

// The checks, on the masks of the row's `words` words.
__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) inline bool check_row( const byte_masks& m, std::size_t words, const char* row, std::size_t size, const run_row_rules& r ) noexcept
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
      const std::uint64_t semicolon = m.words[ w ].semicolon;
      const std::uint64_t space = m.words[ w ].separator;
      const std::uint64_t point = m.words[ w ].point;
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
      const std::uint64_t bit_cells = _pext_u64( ( ( starts & m.words[ w ].bit ) << 1 ) | one_byte_bit, semicolon );
      if( ( column_bits( r.boolean, cells, n ) & ~bit_cells ) != 0 ) {
         return false;
      }
      if( ( semicolon & ( ( ( starts & point ) << 1 ) | one_byte_point ) ) != 0 ) {
         return false;
      }
      if( starts_like_dbl_max( m, w, starts, row, size ) ) {
         return false;
      }
      // Bytes that are no digit, point or separator (signs, exponents): their cells
      // exactly, as cell_check.hpp's scanner does.
      std::uint64_t other = in_row & ~( m.words[ w ].digit | point | semicolon | space );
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
      one_byte_bit = ( starts & m.words[ w ].bit ) >> 63;
      one_byte_point = ( starts & point ) >> 63;
   }
   // Each ';' had its ' ', so a row that ends with ' ' ends with "; ".
   return semicolon_carry == 0 && cells == columns && ( m.words[ words - 1 ].separator >> ( ( size - 1 ) % 64 ) & 1 ) != 0;
}

__attribute__( ( target( BENCHLOG_AVX512_TARGET ) ) ) bool masked_row_avx512( const char* row, std::size_t size, const run_row_rules& r ) noexcept
{
   const std::size_t words = ( size + 63 ) / 64;
   byte_masks m;
   fill_avx512( m, row, size, words, ' ' );
   return check_row( m, words, row, size, r );
}

__attribute__( ( target( BENCHLOG_MASK_TARGET ) ) ) bool masked_row_sse2( const char* row, std::size_t size, const run_row_rules& r ) noexcept
{
   const std::size_t words = ( size + 63 ) / 64;
   byte_masks m;
   fill_sse2( m, row, size, words, ' ' );
   return check_row( m, words, row, size, r );
}

}  // namespace

bool plain_run_row_masked( std::string_view line, const char* readable_end, const run_row_rules& rules ) noexcept
{
   const std::size_t size = line.size();
   if( rules.masks != row_masks_with::none && size >= 2 && size <= 64 * max_words ) {
      // A row the masks refuse may still be plain (a sign or an exponent in a
      // cell across two words): the cell-by-cell scanner has the last word.
      if( rules.masks == row_masks_with::avx512 ) {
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
