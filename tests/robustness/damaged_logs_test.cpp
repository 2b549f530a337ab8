// Thousands of randomly damaged logs through the parser and validator: never a
// crash or a hang, a diagnostic for every rejected log, and the round-trip
// property for every accepted one. Deterministic (fixed seeds) so failures replay.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "benchlog/document.hpp"
#include "benchlog/writer.hpp"
#include "test_paths.hpp"

namespace {

std::string slurp( const std::filesystem::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

std::vector< std::string > seeds()
{
   std::vector< std::string > out;
   for( const auto& dir : { benchlog::test::fixtures_dir() / "valid", benchlog::test::shared_dir() / "corpus" / "dialects" } ) {
      for( const auto& f : benchlog::test::files_in( dir, ".log" ) ) {
         const std::string text = slurp( f );
         if( text.size() < 200000 ) {
            out.push_back( text );
         }
      }
   }
   return out;
}

std::vector< std::string > split_lines( const std::string& text )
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

std::string join( const std::vector< std::string >& lines )
{
   std::string out;
   for( const auto& l : lines ) {
      out += l;
   }
   return out;
}

// One random kind of damage, as real corruption and hostile producers do it.
std::string damage( const std::string& original, std::mt19937_64& rng, std::string& what )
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

}  // namespace

TEST( damaged_logs, never_crash_and_round_trip_what_is_accepted )
{
   const auto inputs = seeds();
   ASSERT_FALSE( inputs.empty() ) << "no seed logs found";
   std::mt19937_64 rng( 20261213 );
   std::size_t accepted = 0;
   std::size_t rejected = 0;
   const int rounds = 4000;
   for( int round = 0; round < rounds; ++round ) {
      const std::string& seed = inputs[ std::size_t( round ) % inputs.size() ];
      std::string what;
      const std::string damaged = damage( seed, rng, what );
      const benchlog::read_result r = benchlog::read_string( damaged, "damaged.log" );
      if( !r.report.valid() ) {
         ++rejected;
         ASSERT_NE( r.report.first_error(), nullptr ) << "round " << round << " (" << what << "): invalid without an error diagnostic";
         const auto* e = r.report.first_error();
         if( !damaged.empty() && e->id != benchlog::code::io_error ) {
            EXPECT_GT( e->pos.line, 0u ) << "round " << round << " (" << what << "): error without a position: " << e->message;
         }
      }
      else {
         ++accepted;
      }
      if( r.parsed ) {
         const std::string written = benchlog::to_log_string( r.doc );
         const benchlog::read_result again = benchlog::read_string( written, "rewritten.log" );
         ASSERT_TRUE( again.parsed ) << "round " << round << " (" << what << "): the writer's output does not parse: " << ( again.report.first_error() ? benchlog::format_text( *again.report.first_error() ).substr( 0, 300 ) : "" );
         const std::string rewritten = benchlog::to_log_string( again.doc );
         if( rewritten != written ) {
            const auto at = std::size_t( std::mismatch( written.begin(), written.end(), rewritten.begin(), rewritten.end() ).first - written.begin() );
            FAIL() << "round " << round << " (" << what << "): second write differs at byte " << at << ": '" << written.substr( at > 40 ? at - 40 : 0, 80 ) << "' vs '" << rewritten.substr( at > 40 ? at - 40 : 0, 80 ) << "'";
         }
      }
   }
   // Both outcomes must occur, or the damage is not testing anything.
   EXPECT_GT( accepted, 0u );
   EXPECT_GT( rejected, std::size_t( rounds / 4 ) );
   std::cout << "[ damaged  ] " << rounds << " damaged logs: " << accepted << " accepted, " << rejected << " rejected\n";
}
