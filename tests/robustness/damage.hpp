// Random damage to benchmark logs, as real corruption and hostile producers do it:
// shared by the robustness suites (parser in process, merge through the CLI).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace benchlog::test {

inline std::string slurp( const std::filesystem::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

inline std::vector< std::string > split_lines( const std::string& text )
{
   std::vector< std::string > lines;
   std::size_t start = 0;
   while( start < text.size() ) {
      const std::size_t lf = text.find( '\n', start );
      const std::size_t end = lf == std::string::npos ? text.size() : lf + 1;
      lines.push_back( text.substr( start, end - start ) );
      start = end;
   }
   return lines;
}

inline std::string join( const std::vector< std::string >& lines )
{
   std::string out;
   for( const auto& l : lines ) {
      out += l;
   }
   return out;
}

// One random kind of damage; `what` names it for failure messages.
inline std::string damage( const std::string& original, std::mt19937_64& rng, std::string& what )
{
   std::string text = original;
   auto pick = [ & ]( std::size_t n ) { return n == 0 ? std::size_t( 0 ) : std::size_t( rng() % n ); };
   auto lines = split_lines( text );
   // Megabyte lines are expensive: one kind in nineteen, the others twice as often.
   std::uint64_t kind = rng() % 19;
   if( kind >= 10 ) {
      kind = ( kind - 10 == 6 ) ? 9 : kind - 10;
   }
   switch( kind ) {
      case 0: {
         what = "bytes flipped";
         for( int k = 0; k < 1 + int( rng() % 8 ) && !text.empty(); ++k ) {
            text[ pick( text.size() ) ] = char( rng() % 256 );
         }
         return text;
      }
      case 1:
         what = "line dropped";
         if( !lines.empty() ) {
            lines.erase( lines.begin() + std::ptrdiff_t( pick( lines.size() ) ) );
         }
         return join( lines );
      case 2:
         what = "line duplicated";
         if( !lines.empty() ) {
            const std::size_t k = pick( lines.size() );
            lines.insert( lines.begin() + std::ptrdiff_t( k ), lines[ k ] );
         }
         return join( lines );
      case 3:
         what = "lines swapped";
         if( lines.size() > 1 ) {
            std::swap( lines[ pick( lines.size() ) ], lines[ pick( lines.size() ) ] );
         }
         return join( lines );
      case 4:
         what = "cut";
         return text.substr( 0, pick( text.size() ) );
      case 5: {
         what = "huge number";
         static const char* huge[] = { "99999999999999999999999999", "1e99999", "-1e99999", "18446744073709551616", "340282366920938463463374607431768211456", "0.000000000000000000000000000000000000000000000001" };
         const std::size_t at = text.find_first_of( "0123456789", pick( text.size() ) );
         if( at != std::string::npos ) {
            const std::size_t end = text.find_first_not_of( "0123456789.e-+", at );
            text.replace( at, ( end == std::string::npos ? text.size() : end ) - at, huge[ rng() % 6 ] );
         }
         return text;
      }
      case 6: {
         what = "megabyte line";
         const std::size_t k = pick( lines.size() );
         const char fill[] = { 'x', ';', ' ', ',', '|', '0' };
         std::string line( ( 1u << 20 ) + pick( 1000 ), fill[ rng() % 6 ] );
         if( rng() % 2 == 0 ) {
            for( std::size_t i = 1; i < line.size(); i += 2 + pick( 5 ) ) {
               line[ i ] = ( rng() % 2 ) ? ';' : ' ';
            }
         }
         lines.insert( lines.begin() + std::ptrdiff_t( k ), line + "\n" );
         return join( lines );
      }
      case 7:
         what = "NUL and control bytes";
         for( int k = 0; k < 4 && !text.empty(); ++k ) {
            text.insert( pick( text.size() ), 1, char( rng() % 32 ) );
         }
         return text;
      case 8:
         what = "CRLF / CR line ends";
         for( auto& l : lines ) {
            if( !l.empty() && l.back() == '\n' && rng() % 3 == 0 ) {
               l.back() = '\r';
               if( rng() % 2 ) {
                  l += '\n';
               }
            }
         }
         return join( lines );
      default: {
         what = "block markers";
         static const char* markers[] = { "<<<|\n", "|>>>\n", "<<<|", "|>>>", ".\n", "0 runs\n" };
         text.insert( pick( text.size() ), markers[ rng() % 6 ] );
         return text;
      }
   }
}

}  // namespace benchlog::test
