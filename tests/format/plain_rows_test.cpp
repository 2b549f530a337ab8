// The whole-row masks of libformat/src/plain_rows.cpp and plain_progress_rows.cpp
// against the cell-by-cell scanners of cell_check.hpp: the same verdict on every
// run and progress row, with SSE2 and with AVX-512 masks (each where the CPU has
// it), on rows made at random from plain values, near misses and damage, of
// every length up to past the masks' limit. And the one table of byte masks
// (benchlog/detail/byte_masks.hpp) that these checks and the converters' row
// scan read, by every way it is built, against a byte loop.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "benchlog/detail/byte_masks.hpp"
#include "plain_rows.hpp"

namespace benchlog::test {
namespace {

using detail::column_rule;
using detail::progress_row_rules;
using detail::row_masks_with;
using detail::run_row_rules;

const std::vector< std::string > values = { "0", "1", "7", "35", "10.3398", "0.000105363", "5.8779e-05", "8.307e-05", "1e5", "-3", "-0.5", "1.94679", "+4", "1.797", "1.79769313486232e+308", "1.7969", "378.791", ".5", "5.", ".", "..", "1.2.3", "", "x", "nan", "12345678901234567890.5", "999999999", "1234567890", "2", "11" };

column_rule random_column( std::mt19937& random )
{
   static const value_kind kinds[] = { value_kind::real, value_kind::real, value_kind::real, value_kind::boolean, value_kind::integer, value_kind::enum_index };
   column_rule c;
   c.kind = kinds[ random() % 6 ];
   c.enum_size = c.kind == value_kind::enum_index ? random() % 12 : 0;
   return c;
}

std::string random_row( std::mt19937& random, const std::vector< column_rule >& columns )
{
   std::string line;
   for( const auto& c : columns ) {
      if( random() % ( columns.size() + 2 ) != 0 ) {
         // A value the column takes, but about once a row any value.
         line += c.kind == value_kind::boolean ? std::string( 1, char( '0' + random() % 2 ) ) : c.kind == value_kind::real ? values[ random() % 8 + 4 ] : std::to_string( random() % ( c.enum_size + 1 ) );
      }
      else {
         line += values[ random() % values.size() ];
      }
      line += "; ";
   }
   switch( random() % 8 ) {
      case 0:
         if( !line.empty() ) {
            line[ random() % line.size() ] = "x;. -e1"[ random() % 7 ];
         }
         break;
      case 1:
         if( !line.empty() ) {
            line.pop_back();
         }
         break;
      case 2:
         line += "0";
         break;
      default:
         break;
   }
   return line;
}

// Bytes after the row that would make it plain if a scanner read past it.
std::string padding( std::mt19937& random )
{
   std::string bytes( random() % 70, ' ' );
   for( char& b : bytes ) {
      b = "0123456789.; e-\n"[ random() % 16 ];
   }
   return bytes;
}

void expect_same_verdicts( std::uint32_t seed, std::size_t max_columns, int rows )
{
   std::mt19937 random( seed );
   std::size_t accepted = 0;
   std::size_t refused = 0;
   for( int i = 0; i < rows; ++i ) {
      std::vector< column_rule > columns( random() % ( max_columns + 1 ) );
      for( auto& c : columns ) {
         c = random_column( random );
      }
      run_row_rules rules = detail::make_run_row_rules( columns );
      const std::string line = random_row( random, columns );
      // The row either ends the input or is followed by more bytes.
      const std::string input = line + ( random() % 2 == 0 ? "" : "\n" + padding( random ) );
      const std::string_view row( input.data(), line.size() );
      const char* const end = input.data() + input.size();
      const bool expected = detail::plain_run_row( row, end, columns );
      const auto available = rules.masks;
      for( const auto masks : { row_masks_with::sse2, row_masks_with::avx512 } ) {
         if( available == row_masks_with::none || ( masks == row_masks_with::avx512 && available != row_masks_with::avx512 ) ) {
            continue;
         }
         rules.masks = masks;
         EXPECT_EQ( detail::plain_run_row_masked( row, end, rules ), expected ) << ( masks == row_masks_with::sse2 ? "SSE2" : "AVX-512" ) << " masks, row '" << line << "'";
      }
      ( expected ? accepted : refused ) += 1;
   }
   // Both verdicts are common, so neither is tested only on its own side.
   EXPECT_GT( accepted, std::size_t( rows / 20 ) );
   EXPECT_GT( refused, std::size_t( rows / 20 ) );
}

TEST( plain_rows, short_rows_as_the_cell_scanner_says )
{
   expect_same_verdicts( 1, 12, 200000 );
}

// Rows of two to eight 64-byte words: cells across words, signs and exponents
// on either side of a word's end.
TEST( plain_rows, long_rows_as_the_cell_scanner_says )
{
   expect_same_verdicts( 2, 70, 40000 );
}

// Past 128 columns or 512 bytes the masks step aside.
TEST( plain_rows, beyond_the_masks_as_the_cell_scanner_says )
{
   expect_same_verdicts( 3, 150, 4000 );
}

// Progress rows: samples of P values, one of them the time, which must differ.
void expect_same_progress_verdicts( std::uint32_t seed, std::size_t max_columns, std::size_t max_samples, int rows )
{
   std::mt19937 random( seed );
   std::vector< std::string_view > expected_times( 64 ), masked_times( 64 );
   std::size_t accepted = 0;
   std::size_t refused = 0;
   for( int i = 0; i < rows; ++i ) {
      std::vector< column_rule > columns( 1 + random() % max_columns );
      for( auto& c : columns ) {
         c = random_column( random );
         if( c.kind == value_kind::enum_index ) {
            c = column_rule{ value_kind::integer, 0 };
         }
      }
      const std::size_t time_column = random() % ( columns.size() + 1 );   // columns.size(): no time
      progress_row_rules rules = detail::make_progress_row_rules( columns, time_column );
      std::string line;
      const std::size_t samples = 1 + random() % max_samples;
      for( std::size_t n = 0; n < samples; ++n ) {
         for( std::size_t k = 0; k < columns.size(); ++k ) {
            if( k == time_column ) {
               // Distinct times, but now and then one again.
               line += std::to_string( random() % 16 == 0 ? 0 : n ) + ( columns[ k ].kind == value_kind::real ? ".05" : "" );
            }
            else if( random() % ( 3 * columns.size() + 2 ) != 0 ) {
               line += columns[ k ].kind == value_kind::boolean ? std::string( 1, char( '0' + random() % 2 ) ) : columns[ k ].kind == value_kind::real ? values[ random() % 8 + 4 ] : std::to_string( random() % 5000 );
            }
            else {
               line += values[ random() % values.size() ];
            }
            line += ",";
         }
         line += ";";
      }
      switch( random() % 8 ) {
         case 0:
            line[ random() % line.size() ] = "x;.,-e1"[ random() % 7 ];
            break;
         case 1:
            line.pop_back();
            break;
         case 2:
            line += "0,";
            break;
         default:
            break;
      }
      const std::string input = line + ( random() % 2 == 0 ? "" : "\n" + padding( random ) );
      const std::string_view row( input.data(), line.size() );
      const char* const end = input.data() + input.size();
      const std::size_t max_times = 1 + random() % 64;
      const bool expected = detail::plain_progress_row( row, end, columns, time_column, expected_times.data(), max_times );
      const auto available = rules.masks;
      for( const auto masks : { row_masks_with::sse2, row_masks_with::avx512 } ) {
         if( available == row_masks_with::none || ( masks == row_masks_with::avx512 && available != row_masks_with::avx512 ) ) {
            continue;
         }
         rules.masks = masks;
         EXPECT_EQ( detail::plain_progress_row_masked( row, end, rules, masked_times.data(), max_times ), expected ) << ( masks == row_masks_with::sse2 ? "SSE2" : "AVX-512" ) << " masks, time column " << time_column << ", at most " << max_times << " samples, row '" << line << "'";
      }
      ( expected ? accepted : refused ) += 1;
   }
   EXPECT_GT( accepted, std::size_t( rows / 20 ) );
   EXPECT_GT( refused, std::size_t( rows / 20 ) );
}

TEST( plain_rows, short_progress_rows_as_the_value_scanner_says )
{
   expect_same_progress_verdicts( 4, 4, 6, 200000 );
}

TEST( plain_rows, long_progress_rows_as_the_value_scanner_says )
{
   expect_same_progress_verdicts( 5, 6, 40, 40000 );
}

TEST( plain_rows, masks_only_for_numbers )
{
   const run_row_rules numbers = detail::make_run_row_rules( { { value_kind::real, 0 }, { value_kind::boolean, 0 }, { value_kind::enum_index, 3 } } );
   const run_row_rules text = detail::make_run_row_rules( { { value_kind::real, 0 }, { value_kind::text, 0 } } );
   EXPECT_EQ( text.masks, row_masks_with::none );
   EXPECT_EQ( numbers.no_point[ 0 ], 6u );
   EXPECT_EQ( numbers.boolean[ 0 ], 2u );
   EXPECT_EQ( numbers.enums[ 0 ], 4u );
   const std::string row = "0.000105363; 1; 2; ";
   EXPECT_TRUE( detail::plain_run_row_masked( row, row.data() + row.size(), numbers ) );
   const std::string bound = "0.000105363; 1; 3; ";
   EXPECT_FALSE( detail::plain_run_row_masked( bound, bound.data() + bound.size(), numbers ) );
   const std::string with_text = "5.8779e-05; a;b c; ";
   EXPECT_TRUE( detail::plain_run_row_masked( with_text, with_text.data() + with_text.size(), text ) );
}

TEST( plain_rows, progress_samples )
{
   const progress_row_rules rules = detail::make_progress_row_rules( { { value_kind::real, 0 }, { value_kind::integer, 0 } }, 0 );
   std::vector< std::string_view > times( 8 );
   const auto plain = [ & ]( const std::string& row ) { return detail::plain_progress_row_masked( row, row.data() + row.size(), rules, times.data(), times.size() ); };
   EXPECT_TRUE( plain( "0.05,1302,;0.1,1802,;" ) );
   EXPECT_FALSE( plain( "0.05,1302,;0.05,1802,;" ) );        // the same time twice
   const progress_row_rules integers = detail::make_progress_row_rules( { { value_kind::integer, 0 }, { value_kind::integer, 0 } }, 0 );
   const std::string uneven = "1,2,3,;4,;";   // three values, then one: six marks as two samples would have
   EXPECT_FALSE( detail::plain_progress_row_masked( uneven, uneven.data() + uneven.size(), integers, times.data(), times.size() ) );
   EXPECT_FALSE( plain( "0.05,13.02,;" ) );                  // a point in an INTEGER
   EXPECT_TRUE( plain( "5.8779e-05,-3,;" ) );
   EXPECT_EQ( detail::make_progress_row_rules( { { value_kind::text, 0 } }, 1 ).masks, row_masks_with::none );
}

// The classes of byte i (of a row of `size` bytes in `text`) as the masks hold them.
detail::byte_mask::word classes_by_bytes( const std::string& text, std::size_t first, std::size_t size, char separator )
{
   detail::byte_mask::word m{};
   for( std::size_t i = 0; i < 64 && first + i < size; ++i ) {
      const char x = text[ first + i ];
      const std::uint64_t at = std::uint64_t( 1 ) << i;
      m.digit |= x >= '0' && x <= '9' ? at : 0;
      m.bit |= x == '0' || x == '1' ? at : 0;
      m.one |= x == '1' ? at : 0;
      m.point |= x == '.' ? at : 0;
      m.semicolon |= x == ';' ? at : 0;
      m.separator |= x == separator ? at : 0;
      const char next = first + i + 1 < text.size() ? text[ first + i + 1 ] : '\0';
      m.cut |= x == ';' && next == separator ? at : 0;
   }
   return m;
}

void expect_classes( const detail::byte_mask::word& got, const detail::byte_mask::word& want, const std::string& row, std::size_t w )
{
   EXPECT_EQ( got.digit, want.digit ) << row << " word " << w;
   EXPECT_EQ( got.bit, want.bit ) << row << " word " << w;
   EXPECT_EQ( got.one, want.one ) << row << " word " << w;
   EXPECT_EQ( got.point, want.point ) << row << " word " << w;
   EXPECT_EQ( got.semicolon, want.semicolon ) << row << " word " << w;
   EXPECT_EQ( got.separator, want.separator ) << row << " word " << w;
}

TEST( byte_masks, every_way_gives_the_classes_of_a_byte_loop )
{
   using namespace detail::byte_mask;
   std::mt19937 random( 23 );
   const std::string alphabet = "0123456789.;, -+eE1x\n\xff";
   const row_masks_with cpu = detail::row_masks_of_this_cpu();
   for( int round = 0; round < 3000; ++round ) {
      const std::size_t size = 1 + random() % 200 + ( round % 10 == 0 ? 300 : 0 );
      std::string text( size + 80, '\0' );   // readable past the row: 16-byte loads, a 65th byte
      for( std::size_t i = 0; i < size; ++i ) {
         text[ i ] = alphabet[ random() % alphabet.size() ];
      }
      const std::string row = text.substr( 0, size );
      const char separator = round % 2 == 0 ? ' ' : ',';
      const std::size_t words = ( size + 63 ) / 64;
      // The converters' blocks: all 64 bytes (past the row too), and the cuts.
      for( std::size_t w = 0; w < words; ++w ) {
         const word all = word_of_64< all_bytes | semicolon_then_separator >( text.data() + 64 * w, separator );
         const word want = classes_by_bytes( text, 64 * w, 64 * w + 64, separator );
         expect_classes( all, want, row, w );
         EXPECT_EQ( all.cut, want.cut ) << row << " word " << w;
         const word marks = word_of_64< semicolon_or_separator >( text.data() + 64 * w, separator );
         EXPECT_EQ( marks.cut, want.semicolon | want.separator ) << row << " word " << w;
         EXPECT_EQ( marks.digit | marks.point | marks.semicolon | marks.separator | marks.bit | marks.one, 0u ) << "classes not asked for";
      }
#if defined( BENCHLOG_MASKED_ROWS )
      if( size > 64 * max_words ) {
         continue;
      }
      // The validator's rows: nothing past the row, a word of zeros after it.
      const auto check = [ & ]( const byte_masks& m ) {
         for( std::size_t w = 0; w < words; ++w ) {
            expect_classes( m.words[ w ], classes_by_bytes( text, 64 * w, size, separator ), row, w );
         }
         expect_classes( m.words[ words ], word{}, row, words );
      };
      if( cpu != row_masks_with::none ) {
         byte_masks m;
         fill_sse2( m, text.data(), size, words, separator );
         check( m );
      }
      if( cpu == row_masks_with::avx512 ) {
         byte_masks m;
         fill_avx512( m, text.data(), size, words, separator );
         check( m );
      }
#else
      ( void )cpu;
#endif
   }
}

}  // namespace
}  // namespace benchlog::test
