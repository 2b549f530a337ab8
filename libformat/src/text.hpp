// Small text helpers shared by the parser, validator and writer.
#pragma once

#include <cstddef>
#include <cstring>
#include <string_view>
#include <vector>

namespace benchlog::detail {

// The line without its "\n" or "\r\n".
inline std::string_view chomp( std::string_view line ) noexcept
{
   if( !line.empty() && line.back() == '\n' ) {
      line.remove_suffix( 1 );
      if( !line.empty() && line.back() == '\r' ) {
         line.remove_suffix( 1 );
      }
   }
   return line;
}

// Splits "v1; v2; ...; vK; " into K cells. Returns true when the row ended with
// the separator, as OMPL writes it; a row without it still gives all its cells
// (the reference reader would lose the last one). An empty row has no cells.
inline bool split_run_row( std::string_view row, std::vector< std::string_view >& cells )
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
   else if( row.back() == ';' ) {
      row.remove_suffix( 1 );   // "v1; v2;" with the final space trimmed
   }
   const char* p = row.data();
   const char* const end = p + row.size();
   const char* cell = p;
   while( p < end ) {
      const void* semi = std::memchr( p, ';', std::size_t( end - p ) );
      if( semi == nullptr ) {
         break;
      }
      const char* s = static_cast< const char* >( semi );
      if( s + 1 < end && s[ 1 ] == ' ' ) {
         cells.emplace_back( cell, std::size_t( s - cell ) );
         cell = s + 2;
         p = cell;
      }
      else {
         p = s + 1;   // a ";" inside a value
      }
   }
   cells.emplace_back( cell, std::size_t( end - cell ) );
   return trailing;
}

// Splits "a,b,c,;a,b,c,;" into samples of values. `samples` keeps the capacity
// of earlier rows; returns the number of samples of this row.
inline std::size_t split_progress_row( std::string_view row, std::vector< std::vector< std::string_view > >& samples )
{
   std::size_t count = 0;
   std::size_t start = 0;
   while( start < row.size() ) {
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

}  // namespace benchlog::detail
