// The converters' own row scan (benchlog/detail/row_scan.hpp) against the
// parser's cuts (benchlog/detail/row_cuts.hpp) and the one-cell number_shape rules
// the writers applied before: random rows of separator, number and other bytes.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "benchlog/detail/number_text.hpp"
#include "benchlog/detail/row_scan.hpp"
#include "benchlog/detail/row_cuts.hpp"

namespace {

using benchlog::detail::number_class;

// What the writers decided from shape_of: copy as an integer, as a decimal, or look closer.
number_class expected_class( std::string_view text )
{
   const auto shape = benchlog::detail::shape_of( text );
   if( !shape.json || benchlog::detail::may_overflow( shape ) ) {
      return number_class::other;
   }
   if( shape.integer ) {
      return text == "-0" ? number_class::other : number_class::integer;
   }
   return number_class::decimal;
}

std::string random_text( std::mt19937& rng, std::size_t max_size )
{
   static const std::string alphabet = "0000111223456789--..eE+;; ; ,,x\t";
   std::uniform_int_distribution< std::size_t > size( 0, max_size );
   std::uniform_int_distribution< std::size_t > pick( 0, alphabet.size() - 1 );
   std::string s( size( rng ), ' ' );
   for( char& c : s ) {
      c = alphabet[ pick( rng ) ];
   }
   return s;
}

// Cells as OMPL writes them, now and then one that is not a plain number;
// up to max_cells of them (rows over 64 bytes cross the masks' words).
std::string random_row( std::mt19937& rng, std::size_t max_cells = 8 )
{
   static const char* const cells[] = { "0", "1", "-1", "-0", "10.3398", "0.000105363", "5.8779e-05", "1e308", "1e309", "0.1e310", "123456789012345678", "0.1234567890123456",
                                        "00", "1.", ".5", "nan", "inf", "", "a; b", "1;2", "-0.5", "-.5", "01.5", "1234567890123456", "123456789012345", "0.123456789012345", "-12.5e3",
                                        "0.0000000000000000012", "1.5.5", "--1", "-", "1-", "12345678901234567890123456789012345678901234567890123456789012345.5" };
   std::uniform_int_distribution< std::size_t > count( 0, max_cells );
   std::uniform_int_distribution< std::size_t > pick( 0, std::size( cells ) - 1 );
   std::uniform_int_distribution< int > coin( 0, 9 );
   std::string row;
   for( std::size_t k = count( rng ); k > 0; --k ) {
      row += coin( rng ) == 0 ? random_text( rng, 6 ) : std::string( cells[ pick( rng ) ] );
      row += "; ";
   }
   if( coin( rng ) < 2 && row.size() >= 2 ) {
      row.resize( row.size() - 2 );   // no separator after the last cell
   }
   return row;
}

// The row in an allocation of its own, followed by `after` (the bytes a scan
// may read, up to the allocation's end, but must not take for the row's): the
// sanitizers see a read past the end.
struct placed_row {
   placed_row( const std::string& text, const std::string& after ) : bytes( new char[ text.size() + after.size() + 1 ] )
   {
      std::memcpy( bytes.get(), text.data(), text.size() );
      std::memcpy( bytes.get() + text.size(), after.data(), after.size() );
      row = std::string_view( bytes.get(), text.size() );
      end = bytes.get() + text.size() + after.size();
   }
   std::unique_ptr< char[] > bytes;
   std::string_view row;
   const char* end;
};

void expect_same_split( const std::string& text, std::size_t max_cells = benchlog::limits{}.max_properties + 1, const std::string& after = "" )
{
   const placed_row placed( text, after );
   const std::string_view row = placed.row;
   std::vector< std::string_view > cut;
   const bool trailing = benchlog::detail::split_run_row( row, cut, max_cells );
   std::vector< benchlog::detail::scanned_cell > scanned;
   benchlog::detail::row_masks masks;
   EXPECT_EQ( benchlog::detail::scan_run_row( row, scanned, masks, after.empty() ? nullptr : placed.end, max_cells ), trailing ) << '"' << row << '"';
   ASSERT_EQ( scanned.size(), cut.size() ) << '"' << row << '"';
   for( std::size_t k = 0; k < cut.size(); ++k ) {
      EXPECT_EQ( scanned[ k ].text(), cut[ k ] ) << '"' << row << "\" cell " << k;
      EXPECT_EQ( int( scanned[ k ].kind ), int( expected_class( cut[ k ] ) ) ) << '"' << cut[ k ] << '"';
      if( scanned[ k ].kind != number_class::other ) {
         EXPECT_EQ( scanned[ k ].long_digits, benchlog::detail::shape_of( cut[ k ] ).significant > 15 ) << '"' << cut[ k ] << '"';
      }
   }
}

}  // namespace

TEST( RowScan, CellsAndClassesAsTheParserAndShapeOf )
{
   for( const char* row : { "", "; ", "; ; ", "a; ; ", "1; 2; 3; ", "1; 2; 3", "1;2; ", ";;  ", "-0; 0; -5; ", "0.000000000000000000123; 12345678901234567; " } ) {
      expect_same_split( row );
   }
   std::mt19937 rng( 16 );
   for( int k = 0; k < 20000; ++k ) {
      expect_same_split( random_row( rng ) );
      expect_same_split( random_row( rng, 40 ) );
      expect_same_split( random_text( rng, 40 ) );
      expect_same_split( random_text( rng, 200 ) );
      expect_same_split( random_row( rng, 40 ), 1 + k % 7 );   // the rest of a long row in its last cell
      expect_same_split( random_row( rng, 40 ), benchlog::limits{}.max_properties + 1, random_text( rng, 80 ) );   // read in place
      expect_same_split( random_row( rng ), benchlog::limits{}.max_properties + 1, " " + random_text( rng, 80 ) );
   }
   // A "; " across the masks' 64-byte words, and cells of 63, 64 and 65 bytes.
   for( std::size_t at = 60; at < 68; ++at ) {
      expect_same_split( std::string( at, '1' ) + "; 2; " );
      expect_same_split( "0." + std::string( at, '5' ) + "; 0." + std::string( at, '0' ) + "1; " );
   }
}

TEST( RowScan, NumberClassOfOneCell )
{
   std::mt19937 rng( 61 );
   for( int k = 0; k < 100000; ++k ) {
      const std::string text = random_text( rng, 24 );
      const auto cell = benchlog::detail::classify( text );
      ASSERT_EQ( int( cell.kind ), int( expected_class( text ) ) ) << '"' << text << '"';
   }
   // Long digit runs (eight at a time) and the overflow edge.
   for( const char* text : { "12345678", "123456789012345678901234", "-0.00000000000000001234567890123456", "1e308", "9e308", "10e307", "0.001e311", "1" } ) {
      const auto cell = benchlog::detail::classify( text );
      EXPECT_EQ( int( cell.kind ), int( expected_class( text ) ) ) << text;
      EXPECT_EQ( cell.long_digits, cell.kind != number_class::other && benchlog::detail::shape_of( text ).significant > 15 ) << text;
   }
}

TEST( RowScan, ProgressSamplesAsTheParser )
{
   std::mt19937 rng( 7 );
   std::vector< std::vector< std::string_view > > expected;
   benchlog::detail::progress_cells cells;
   benchlog::detail::row_masks masks;
   for( int k = 0; k < 40000; ++k ) {
      const std::string text = k % 4 == 0 ? random_text( rng, 40 ) : k % 4 == 1 ? random_text( rng, 200 ) : random_row( rng, k % 4 == 2 ? 8 : 40 );
      const placed_row placed( text, k % 3 == 0 ? std::string() : random_text( rng, 80 ) );
      const std::string_view row = placed.row;
      expected.resize( benchlog::detail::split_progress_row( row, expected ) );
      benchlog::detail::scan_progress_cells( row, cells, masks, placed.end );
      ASSERT_EQ( cells.ends.size(), expected.size() ) << '"' << row << '"';
      std::size_t at = 0;
      for( std::size_t s = 0; s < expected.size(); ++s ) {
         ASSERT_EQ( cells.ends[ s ] - at, expected[ s ].size() ) << '"' << row << "\" sample " << s;
         for( const std::string_view value : expected[ s ] ) {
            const auto& cell = cells.values[ at++ ];
            EXPECT_EQ( cell.text(), value ) << '"' << row << '"';
            EXPECT_EQ( int( cell.kind ), int( expected_class( value ) ) ) << '"' << value << '"';
            if( cell.kind != number_class::other ) {
               EXPECT_EQ( cell.long_digits, benchlog::detail::shape_of( value ).significant > 15 ) << '"' << value << '"';
            }
         }
      }
      EXPECT_EQ( at, cells.values.size() ) << '"' << row << '"';
   }
}
