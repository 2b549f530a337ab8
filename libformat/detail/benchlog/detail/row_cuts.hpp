// The parser's cuts of a row (spec/format.md), which every reader of rows
// follows: the parser's split when a handler wants cells, the validator's exact
// path, and the CSV writer's progress samples (row_scan.hpp finds the same cuts
// from the row's masks and classifies the cells too).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "benchlog/detail/byte_masks.hpp"

namespace benchlog::detail {

// Splits "v1; v2; ...; vK; " into K cells (at most max_cells: the rest stays in the last). Returns true when the row ended with
// the separator, as OMPL writes it; a row without it still gives all its cells
// (the reference reader would lose the last one). An empty row has no cells.
inline bool split_run_row( std::string_view row, std::vector< std::string_view >& cells, std::size_t max_cells = std::size_t( -1 ) )
{
   cells.clear();
   if( row.empty() ) {
      return true;
   }
   bool trailing = false;
   if( row.size() >= 2 && row[ row.size() - 2 ] == ';' && row.back() == ' ' ) {
      row.remove_suffix( 2 );
      trailing = true;
   }
   const char* const begin = row.data();
   const std::size_t n = row.size();
   std::size_t cell = 0;
   // A cut at the ';' at k when a space follows (k + 1 < n).
   const auto cut = [ & ]( std::size_t k ) {
      if( begin[ k + 1 ] == ' ' && cells.size() + 1 < max_cells && k >= cell ) {
         cells.emplace_back( begin + cell, k - cell );
         cell = k + 2;
      }
   };
   std::size_t k = 0;
   // 16 bytes at a time: the ';' of a chunk as bits, each cut in order.
   for( ; k + 17 <= n; k += 16 ) {
      byte_mask::word m{};
      byte_mask::add_16< byte_mask::semicolon_bytes >( m, begin + k, 0, ';' );
      for( auto semis = unsigned( m.semicolon ); semis != 0; semis &= semis - 1 ) {
         cut( k + std::size_t( __builtin_ctz( semis ) ) );
      }
   }
   for( ; k + 1 < n; ++k ) {
      if( begin[ k ] == ';' ) {
         cut( k );
      }
   }
   const char* const end = begin + n;
   const char* const cell_begin = begin + cell;
   cells.emplace_back( cell_begin, std::size_t( end - cell_begin ) );
   return trailing;
}

// Splits "a,b,c,;a,b,c,;" into samples of values (at most max_samples). `samples` keeps the capacity
// of earlier rows; returns the number of samples of this row.
inline std::size_t split_progress_row( std::string_view row, std::vector< std::vector< std::string_view > >& samples, std::size_t max_samples = std::size_t( -1 ) )
{
   std::size_t count = 0;
   std::size_t start = 0;
   while( start < row.size() && count < max_samples ) {
      std::size_t semi = row.find( ';', start );
      const bool closed = semi != std::string_view::npos;
      if( !closed ) {
         semi = row.size();
      }
      std::string_view sample = row.substr( start, semi - start );
      if( count == samples.size() ) {
         samples.emplace_back();
      }
      auto& values = samples[ count++ ];
      values.clear();
      if( !sample.empty() && sample.back() == ',' ) {
         sample.remove_suffix( 1 );
      }
      std::size_t v = 0;
      while( true ) {
         const std::size_t comma = sample.find( ',', v );
         values.push_back( sample.substr( v, comma == std::string_view::npos ? std::string_view::npos : comma - v ) );
         if( comma == std::string_view::npos ) {
            break;
         }
         v = comma + 1;
      }
      start = semi + 1;
   }
   return count;
}

// The number of samples split_progress_row finds in the row, without splitting it.
inline std::size_t count_progress_samples( std::string_view row, std::size_t max_samples = std::size_t( -1 ) ) noexcept
{
   std::size_t count = 0;
   for( std::size_t start = 0; start < row.size() && count < max_samples; ++count ) {
      const std::size_t semi = row.find( ';', start );
      start = semi == std::string_view::npos ? row.size() : semi + 1;
   }
   return count;
}

}  // namespace benchlog::detail
