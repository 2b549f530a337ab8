// Parse, then write: every fixture and every corpus log comes back byte for byte
// (spec/format.md 7), and the normalized layout is OMPL's exactly.
#include <gtest/gtest.h>

#include <map>

#include "benchlog/document.hpp"
#include "benchlog/writer.hpp"
#include "format_support.hpp"

namespace benchlog::test {
namespace {

// Writer gaps this suite found (reported; the writer is not this suite's to fix).
// A log listed here must still differ: remove its entry once the gap is closed.
const std::map< std::string, const char* > known_gaps = {
   { "edge-blank-lines-at-end.log", "blank lines after the last planner are dropped" },
};

void expect_round_trip( const fs::path& log, bool must_parse )
{
   SCOPED_TRACE( label( log ) );
   const std::string original = slurp( log );
   const read_result read = read_file( log.string() );
   if( !read.parsed ) {
      EXPECT_FALSE( must_parse ) << joined( positions_and_codes( read.report ) );
      return;
   }
   const std::string written = to_log_string( read.doc );
   if( const auto gap = known_gaps.find( log.filename().string() ); gap != known_gaps.end() ) {
      EXPECT_NE( written, original ) << label( log ) << " round-trips now: remove it from known_gaps (" << gap->second << ")";
      return;
   }
   if( written != original ) {
      std::size_t at = 0;
      while( at < written.size() && at < original.size() && written[ at ] == original[ at ] ) {
         ++at;
      }
      ADD_FAILURE() << label( log ) << " differs after parse and write at byte " << at << " of " << original.size() << ": written \"" << written.substr( at, 40 ) << "\", read \"" << original.substr( at, 40 ) << "\"";
   }
}

TEST( round_trip, valid_fixtures )
{
   for( const auto& log : valid_fixtures() ) {
      expect_round_trip( log, true );
   }
}

// Semantic errors do not stop the document: those logs round-trip too.
TEST( round_trip, invalid_fixtures_that_parse )
{
   std::size_t parsed = 0;
   for( const auto& log : invalid_fixtures() ) {
      const read_result read = read_file( log.string() );
      parsed += read.parsed ? 1 : 0;
      expect_round_trip( log, false );
   }
   for( const auto& log : strict_fixtures() ) {
      expect_round_trip( log, true );
   }
   EXPECT_GE( parsed, 30u );
}

TEST( round_trip, corpus_logs )
{
   if( !have_shared_corpus() ) {
      GTEST_SKIP() << "shared corpus not available";
   }
   const auto logs = corpus_logs();
   ASSERT_GE( logs.size(), 26u );
   for( const auto& log : logs ) {
      expect_round_trip( log, log.filename() != "edge_dupcol.log" );
   }
}

// --normalize: LF, a final newline and "; " after every value; everything else as read.
// (edge-crlf.log is a known gap: the text of multi-line blocks keeps its CR LF.)
TEST( round_trip, normalized_layout_is_ompls )
{
   for( const char* name : { "edge-no-final-newline.log", "edge-no-trailing-separator.log" } ) {
      SCOPED_TRACE( name );
      const read_result read = read_file( ( fixtures_dir() / "valid" / name ).string() );
      ASSERT_TRUE( read.parsed );
      write_options normalize;
      normalize.keep_layout = false;
      const std::string written = to_log_string( read.doc, normalize );
      EXPECT_EQ( written, slurp( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ) );
      const auto again = validate_string( written, "normalized" );
      EXPECT_TRUE( again.diagnostics.empty() ) << joined( positions_and_codes( again ) );
   }
}

}  // namespace
}  // namespace benchlog::test
