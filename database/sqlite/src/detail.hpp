// The back end's own helpers over the SQLite layer (benchlog/sqlite_connection.hpp).
#pragma once

#include <string_view>

#include "benchlog/sqlite_connection.hpp"

namespace benchlog::sqlite::detail {

// ASCII case-insensitive equality, as SQLite compares identifiers.
inline bool iequals( std::string_view a, std::string_view b ) noexcept
{
   if( a.size() != b.size() ) {
      return false;
   }
   for( std::size_t i = 0; i < a.size(); ++i ) {
      char x = a[ i ];
      char y = b[ i ];
      x = ( x >= 'A' && x <= 'Z' ) ? char( x + 32 ) : x;
      y = ( y >= 'A' && y <= 'Z' ) ? char( y + 32 ) : y;
      if( x != y ) {
         return false;
      }
   }
   return true;
}

}  // namespace benchlog::sqlite::detail
