// ASCII case folding for identifiers and type names, the one copy every library uses.
// Not std::tolower: that follows the C locale, which a Python interpreter sets from the
// environment (LC_CTYPE), and SQLite and PostgreSQL fold unquoted names in ASCII only.
#pragma once

#include <cstddef>
#include <string_view>

namespace benchlog {

// True when a and b are equal but for the case of the ASCII letters A-Z.
[[nodiscard]] inline bool iequals( std::string_view a, std::string_view b ) noexcept
{
   if( a.size() != b.size() ) {
      return false;
   }
   for( std::size_t i = 0; i < a.size(); ++i ) {
      const char x = a[ i ] >= 'A' && a[ i ] <= 'Z' ? char( a[ i ] + 32 ) : a[ i ];
      const char y = b[ i ] >= 'A' && b[ i ] <= 'Z' ? char( b[ i ] + 32 ) : b[ i ];
      if( x != y ) {
         return false;
      }
   }
   return true;
}

}  // namespace benchlog
