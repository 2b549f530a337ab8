// The planners' columns from the header lines of a log, without parsing its
// rows (benchlog/csv.hpp, scan_planners): the CSV writer's header comes first.
#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/csv.hpp"
#include "benchlog/detail/byte_masks.hpp"
#include "benchlog/value.hpp"

namespace benchlog::csv {

namespace {

// The line at `at` without its line end; `at` moves past it.
bool next_line( std::string_view input, std::size_t& at, std::string_view& line )
{
   if( at >= input.size() ) {
      return false;
   }
   const void* nl = std::memchr( input.data() + at, '\n', input.size() - at );
   const std::size_t end = nl == nullptr ? input.size() : std::size_t( static_cast< const char* >( nl ) - input.data() );
   line = input.substr( at, end - at );
   if( !line.empty() && line.back() == '\r' ) {
      line.remove_suffix( 1 );
   }
   at = nl == nullptr ? input.size() : end + 1;
   return true;
}

bool skip_lines( std::string_view input, std::size_t& at, std::uint64_t n )
{
   // Whole blocks while the n-th line end lies past them, then a memchr per line.
   while( n > 64 && input.size() - std::min( at, input.size() ) >= 64 ) {
      const unsigned ends = benchlog::detail::byte_mask::line_ends_in_block( input.data() + at );
      if( ends >= n ) {
         break;
      }
      n -= ends;
      at += 64;
   }
   for( std::uint64_t k = 0; k < n; ++k ) {
      if( at >= input.size() ) {
         return false;
      }
      const void* nl = std::memchr( input.data() + at, '\n', input.size() - at );
      at = nl == nullptr ? input.size() : std::size_t( static_cast< const char* >( nl ) - input.data() ) + 1;
   }
   return true;
}

// "<count> <words>" with exactly these words.
std::optional< std::uint64_t > count_with( std::string_view line, std::string_view words )
{
   const std::size_t space = line.find( ' ' );
   if( space == std::string_view::npos || line.substr( space + 1 ) != words ) {
      return std::nullopt;
   }
   return parse_uint64( line.substr( 0, space ) );
}

std::string property_name( std::string_view line )
{
   const std::size_t space = line.rfind( ' ' );
   return std::string( space == std::string_view::npos ? line : line.substr( 0, space ) );
}

}  // namespace

std::optional< std::vector< planner_columns > > scan_planners( std::string_view input, std::size_t start )
{
   std::vector< planner_columns > out;
   std::size_t at = start;
   std::string_view line;
   while( next_line( input, at, line ) ) {
      if( line.find_first_not_of( " \t" ) == std::string_view::npos ) {
         // Only blank lines may follow the last planner.
         while( next_line( input, at, line ) ) {
            if( line.find_first_not_of( " \t" ) != std::string_view::npos ) {
               return std::nullopt;
            }
         }
         break;
      }
      planner_columns c;
      std::optional< std::uint64_t > n;
      if( !next_line( input, at, line ) || !( n = count_with( line, "common properties" ) ) ) {
         return std::nullopt;
      }
      for( std::uint64_t k = 0; k < *n; ++k ) {
         if( !next_line( input, at, line ) ) {
            return std::nullopt;
         }
         const std::size_t eq = line.find( " = " );
         if( eq == std::string_view::npos ) {
            return std::nullopt;
         }
         c.common_properties.emplace_back( line.substr( 0, eq ) );
      }
      if( !next_line( input, at, line ) || !( n = count_with( line, "properties for each run" ) ) ) {
         return std::nullopt;
      }
      for( std::uint64_t k = 0; k < *n; ++k ) {
         if( !next_line( input, at, line ) || line.find_first_of( ";," ) != std::string_view::npos ) {
            return std::nullopt;
         }
         c.run_properties.push_back( property_name( line ) );
      }
      if( !next_line( input, at, line ) || !( n = count_with( line, "runs" ) ) || !skip_lines( input, at, *n ) || !next_line( input, at, line ) ) {
         return std::nullopt;
      }
      if( line != "." ) {
         if( !( n = count_with( line, "progress properties for each run" ) ) ) {
            return std::nullopt;
         }
         for( std::uint64_t k = 0; k < *n; ++k ) {
            if( !next_line( input, at, line ) || line.find_first_of( ";," ) != std::string_view::npos ) {
               return std::nullopt;
            }
            c.progress_properties.push_back( property_name( line ) );
         }
         if( !next_line( input, at, line ) || !( n = count_with( line, "runs" ) ) || !skip_lines( input, at, *n ) || !next_line( input, at, line ) || line != "." ) {
            return std::nullopt;
         }
      }
      out.push_back( std::move( c ) );
   }
   return out;
}

}  // namespace benchlog::csv
