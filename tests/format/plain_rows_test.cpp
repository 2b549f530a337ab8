// The whole-row masks of libformat/src/plain_rows.cpp against the cell-by-cell
// scanner of cell_check.hpp: the same verdict on every row, with SSE2 and with
// AVX-512 masks (each where the CPU has it), on rows made at random from plain
// values, near misses and damage, of every length up to past the masks' limit.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "plain_rows.hpp"

namespace benchlog::test {
namespace {

using detail::column_rule;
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
      for( const auto masks : { run_row_rules::sse2, run_row_rules::avx512 } ) {
         if( available == run_row_rules::no_masks || ( masks == run_row_rules::avx512 && available != run_row_rules::avx512 ) ) {
            continue;
         }
         rules.masks = masks;
         EXPECT_EQ( detail::plain_run_row_masked( row, end, rules ), expected ) << ( masks == run_row_rules::sse2 ? "SSE2" : "AVX-512" ) << " masks, row '" << line << "'";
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

TEST( plain_rows, masks_only_for_numbers )
{
   const run_row_rules numbers = detail::make_run_row_rules( { { value_kind::real, 0 }, { value_kind::boolean, 0 }, { value_kind::enum_index, 3 } } );
   const run_row_rules text = detail::make_run_row_rules( { { value_kind::real, 0 }, { value_kind::text, 0 } } );
   EXPECT_EQ( text.masks, run_row_rules::no_masks );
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

}  // namespace
}  // namespace benchlog::test
