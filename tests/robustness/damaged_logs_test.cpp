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
#include "damage.hpp"
#include "test_paths.hpp"

namespace {

using benchlog::test::damage;
using benchlog::test::slurp;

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
