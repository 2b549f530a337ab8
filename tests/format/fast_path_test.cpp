// The validator's fast path (libformat/src/cell_check.hpp) against its exact
// path: whenever plain_run_row or plain_progress_row accepts a row, splitting it
// and checking every cell with check_cell must find nothing to report. Rows are
// built at random from pieces that make numbers, near-numbers, words and
// separators, so most are rejected and many are accepted near the edges
// (signs, exponents, DBL_MAX, enum bounds, empty cells, missing separators).
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <vector>

#include "cell_check.hpp"
#include "text.hpp"

namespace benchlog::test {
namespace {

using detail::cell_check;
using detail::column_rule;

const std::vector< std::string > pieces = { "0", "1", "7", "42", "123456", "9999999999", ".", "e", "E", "-", "+", "e-05", "e+308", "1.797", "1.79769313486232e+308", "nan", "inf", "-inf", "true", "x", " ", ";", "; ", ",", ",;", "", "0.5", "10.3398" };

std::string random_cell( std::mt19937& random )
{
   std::uniform_int_distribution< std::size_t > count( 0, 3 );
   std::uniform_int_distribution< std::size_t > which( 0, pieces.size() - 1 );
   std::string cell;
   for( std::size_t n = count( random ); n > 0; --n ) {
      cell += pieces[ which( random ) ];
   }
   return cell;
}

std::vector< column_rule > random_columns( std::mt19937& random, bool progress )
{
   std::uniform_int_distribution< int > kind( 0, 5 );
   std::uniform_int_distribution< std::size_t > size( 0, 12 );
   std::vector< column_rule > columns( std::uniform_int_distribution< std::size_t >( progress ? 1 : 0, 6 )( random ) );
   for( auto& c : columns ) {
      c.kind = value_kind( kind( random ) );
      if( progress && c.kind == value_kind::unknown ) {
         c.kind = value_kind::text;   // as the validator maps it
      }
      c.enum_size = c.kind == value_kind::enum_index && !progress ? size( random ) : 0;
   }
   return columns;
}

// What follows a row in the input: nothing, or bytes that would make the row
// plain if the scanner read past its end.
std::string random_padding( std::mt19937& random )
{
   static const char bytes[] = "0123456789.; e-,\n";
   std::string padding( random() % 100, ' ' );
   for( char& c : padding ) {
      c = bytes[ random() % ( sizeof( bytes ) - 1 ) ];
   }
   return padding;
}

// The exact path's verdict on a run row: no diagnostic at all.
bool exact_run_row_clean( const std::string& line, const std::vector< column_rule >& columns )
{
   std::vector< std::string_view > cells;
   const bool trailing = detail::split_run_row( line, cells );
   if( !trailing || cells.size() != columns.size() ) {
      return false;
   }
   for( std::size_t k = 0; k < cells.size(); ++k ) {
      if( columns[ k ].kind == value_kind::real && detail::plain_decimal( cells[ k ] ) ) {
         continue;
      }
      if( detail::check_cell( cells[ k ], columns[ k ].kind, columns[ k ].enum_size ) != cell_check::ok ) {
         return false;
      }
   }
   return true;
}

// The exact path's verdict on a progress row: no diagnostic (values not bad,
// not nonstandard, no comma decimals, each sample complete, times distinct).
bool exact_progress_row_clean( const std::string& line, const std::vector< column_rule >& columns, std::size_t time_column )
{
   std::vector< std::vector< std::string_view > > samples;
   samples.resize( detail::split_progress_row( line, samples ) );
   std::set< std::string_view > times;
   for( const auto& sample : samples ) {
      if( sample.size() != columns.size() ) {
         return false;
      }
      for( std::size_t k = 0; k < sample.size(); ++k ) {
         const cell_check c = detail::check_cell( sample[ k ], columns[ k ].kind, 0 );
         if( c == cell_check::bad || c == cell_check::nonstandard || c == cell_check::comma ) {
            return false;
         }
      }
      if( time_column < columns.size() && !times.insert( sample[ time_column ] ).second ) {
         return false;
      }
   }
   return true;
}

TEST( fast_path, accepted_run_rows_are_clean )
{
   std::mt19937 random( 16 );
   std::size_t accepted = 0;
   for( int i = 0; i < 400000; ++i ) {
      const auto columns = random_columns( random, false );
      std::string line;
      for( std::size_t k = 0; k < columns.size(); ++k ) {
         line += random_cell( random );
         if( random() % 8 != 0 ) {
            line += "; ";
         }
      }
      // The fast path may read 16 bytes past the row: the input goes on.
      const std::string input = line + "\n" + random_padding( random );
      const std::string_view row( input.data(), line.size() );
      if( detail::plain_run_row( row, input.data() + input.size(), columns ) ) {
         ++accepted;
         EXPECT_TRUE( exact_run_row_clean( line, columns ) ) << "row '" << line << "'";
      }
   }
   EXPECT_GT( accepted, 1000u );
}

TEST( fast_path, accepted_progress_rows_are_clean )
{
   std::mt19937 random( 17 );
   std::size_t accepted = 0;
   std::vector< std::string_view > times( 8 );
   for( int i = 0; i < 300000; ++i ) {
      const auto columns = random_columns( random, true );
      const std::size_t time_column = random() % ( columns.size() + 1 );
      std::string line;
      for( std::size_t s = random() % 4; s > 0; --s ) {
         for( std::size_t k = 0; k < columns.size(); ++k ) {
            line += random_cell( random );
            if( random() % 8 != 0 ) {
               line += ",";
            }
         }
         if( random() % 8 != 0 ) {
            line += ";";
         }
      }
      const std::string input = line + "\n" + random_padding( random );
      const std::string_view row( input.data(), line.size() );
      if( detail::plain_progress_row( row, input.data() + input.size(), columns, time_column, times.data(), times.size() ) ) {
         ++accepted;
         EXPECT_TRUE( exact_progress_row_clean( line, columns, time_column ) ) << "row '" << line << "'";
      }
   }
   EXPECT_GT( accepted, 1000u );
}

// Long rows cross the scanner's 64-byte windows: every row of plain cells is
// accepted wherever its cells fall, and a damaged one never is.
TEST( fast_path, long_run_rows_across_windows )
{
   std::mt19937 random( 19 );
   const std::vector< std::string > plain = { "0", "1", "35", "10.3398", "0.000105363", "5.8779e-05", "-3", "1.94679", "378.791", "123456789012345678901234567890.5" };
   std::size_t damaged = 0;
   for( int i = 0; i < 100000; ++i ) {
      std::vector< column_rule > columns( 1 + random() % 40 );
      std::string line;
      for( auto& c : columns ) {
         std::string cell = plain[ random() % plain.size() ];
         const bool integral = cell.find_first_not_of( "0123456789" ) == std::string::npos;
         c.kind = integral && random() % 2 == 0 ? value_kind::integer : value_kind::real;
         if( random() % 16 == 0 ) {
            c.kind = value_kind::text;
            cell = "a;b c";
         }
         line += cell + "; ";
      }
      const bool damage = random() % 4 == 0;
      if( damage ) {
         line[ random() % line.size() ] = "x;  "[ random() % 4 ];
      }
      const std::string input = line + "\n" + random_padding( random );
      const std::string_view row( input.data(), line.size() );
      const bool accepted = detail::plain_run_row( row, input.data() + input.size(), columns );
      const bool clean = exact_run_row_clean( line, columns );
      if( accepted ) {
         EXPECT_TRUE( clean ) << "row '" << line << "'";
      }
      if( !damage ) {
         EXPECT_TRUE( accepted ) << "row '" << line << "'";
      }
      damaged += damage && !accepted ? 1 : 0;
   }
   EXPECT_GT( damaged, 1000u );
}

// Progress rows of many samples cross the windows too.
TEST( fast_path, long_progress_rows_across_windows )
{
   std::mt19937 random( 20 );
   const std::vector< std::string > plain = { "0", "1302", "1.93631", "0.05", "5.8779e-05", "-2", "123456789012345678901234567890123456789012345678901234567890123456789.5" };   // no nan or inf: those take the exact path
   std::vector< std::string_view > times( 64 );
   std::size_t damaged = 0;
   for( int i = 0; i < 50000; ++i ) {
      std::vector< column_rule > columns( 1 + random() % 4 );
      for( auto& c : columns ) {
         c.kind = random() % 8 == 0 ? value_kind::text : value_kind::real;
      }
      const std::size_t time_column = random() % columns.size();
      std::string line;
      const std::size_t samples = 1 + random() % 40;
      for( std::size_t s = 0; s < samples; ++s ) {
         for( std::size_t k = 0; k < columns.size(); ++k ) {
            // Distinct times; other values at random, words in text columns.
            line += k == time_column ? std::to_string( s ) + ".5" : columns[ k ].kind == value_kind::text ? "a b" : plain[ random() % plain.size() ];
            line += ",";
         }
         line += ";";
      }
      const bool damage = random() % 4 == 0;
      if( damage ) {
         line[ random() % line.size() ] = "x;,."[ random() % 4 ];
      }
      const std::string input = line + "\n" + random_padding( random );
      const std::string_view row( input.data(), line.size() );
      const bool accepted = detail::plain_progress_row( row, input.data() + input.size(), columns, time_column, times.data(), times.size() );
      if( accepted ) {
         EXPECT_TRUE( exact_progress_row_clean( line, columns, time_column ) ) << "row '" << line << "'";
      }
      if( !damage ) {
         EXPECT_TRUE( accepted ) << "row '" << line << "'";
      }
      damaged += damage && !accepted ? 1 : 0;
   }
   EXPECT_GT( damaged, 1000u );
}

// Rows as OMPL writes them are accepted (else the fast path would not be one).
TEST( fast_path, common_rows_are_accepted )
{
   const std::vector< column_rule > run = { { value_kind::real, 0 }, { value_kind::boolean, 0 }, { value_kind::integer, 0 }, { value_kind::enum_index, 10 }, { value_kind::real, 0 }, { value_kind::text, 0 } };
   const std::string row = "0.000105363; 1; 35; 6; 10.3398; RRT; ";
   EXPECT_TRUE( detail::plain_run_row( row, row.data() + row.size(), run ) );
   const std::string exponent = "5.8779e-05; 0; -3; 9; 2; a;b; ";
   EXPECT_TRUE( detail::plain_run_row( exponent, exponent.data() + exponent.size(), run ) );
   const std::vector< column_rule > progress = { { value_kind::real, 0 }, { value_kind::integer, 0 }, { value_kind::real, 0 } };
   const std::string samples = "1.93631,1302,0.05,;1.9347,1802,0.1,;";
   std::vector< std::string_view > times( 4 );
   EXPECT_TRUE( detail::plain_progress_row( samples, samples.data() + samples.size(), progress, 2, times.data(), times.size() ) );
   const std::string repeated = "1.93631,1302,0.05,;1.9347,1802,0.05,;";
   EXPECT_FALSE( detail::plain_progress_row( repeated, repeated.data() + repeated.size(), progress, 2, times.data(), times.size() ) );
}

// split_run_row (16 bytes at a time) against the byte loop it replaced.
std::vector< std::string_view > split_byte_by_byte( std::string_view row, std::size_t max_cells, bool& trailing )
{
   std::vector< std::string_view > cells;
   trailing = row.empty();
   if( row.empty() ) {
      return cells;
   }
   if( row.size() >= 2 && row[ row.size() - 2 ] == ';' && row.back() == ' ' ) {
      row.remove_suffix( 2 );
      trailing = true;
   }
   std::size_t cell = 0;
   for( std::size_t k = 0; k + 1 < row.size(); ++k ) {
      if( row[ k ] == ';' && row[ k + 1 ] == ' ' && cells.size() + 1 < max_cells ) {
         cells.push_back( row.substr( cell, k - cell ) );
         cell = k + 2;
         ++k;
      }
   }
   cells.push_back( row.substr( cell ) );
   return cells;
}

TEST( fast_path, split_run_row_cuts_as_the_byte_loop )
{
   std::mt19937 random( 18 );
   std::vector< std::string_view > cells;
   for( int i = 0; i < 200000; ++i ) {
      std::string row;
      for( std::size_t n = random() % 24; n > 0; --n ) {
         row += random_cell( random );
      }
      const std::size_t max_cells = random() % 4 == 0 ? 1 + random() % 5 : std::size_t( -1 );
      bool expected_trailing = false;
      const auto expected = split_byte_by_byte( row, max_cells, expected_trailing );
      const bool trailing = detail::split_run_row( row, cells, max_cells );
      EXPECT_EQ( trailing, expected_trailing ) << "row '" << row << "'";
      EXPECT_EQ( cells, expected ) << "row '" << row << "'";
   }
}

}  // namespace
}  // namespace benchlog::test
