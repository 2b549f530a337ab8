// Small text helpers shared by the parser, validator and writer.
#pragma once

#include <string_view>

#include "benchlog/detail/row_cuts.hpp"   // split_run_row, split_progress_row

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

}  // namespace benchlog::detail
