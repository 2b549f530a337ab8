// The numbers of the report's summary tables against SQL queries on the same
// database, and well-formed HTML, for real databases: built at test time from the
// public logs by Debian's ompl_benchmark_statistics, and the public databases.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "report_support.hpp"

namespace benchlog::report::test {
namespace {

struct source {
   std::string name;
   std::vector< std::string > logs;  // corpus paths; empty = use database
   std::string database;             // corpus path of a ready database
};

void PrintTo( const source& s, std::ostream* os )
{
   *os << s.name;
}

std::vector< fs::path > corpus_files( const std::vector< std::string >& relative )
{
   std::vector< fs::path > out;
   for( const auto& r : relative ) {
      if( r.back() == '*' ) {
         // A prefix: every .log of corpus/public starting with it.
         const fs::path dir = benchlog::test::shared_dir() / "corpus" / "public";
         for( const auto& f : benchlog::test::files_in( dir, ".log" ) ) {
            if( f.filename().string().rfind( r.substr( 0, r.size() - 1 ), 0 ) == 0 ) {
               out.push_back( f );
            }
         }
         continue;
      }
      out.push_back( benchlog::test::shared_dir() / "corpus" / r );
   }
   return out;
}

// Type 7 quantile computed by SQLite alone (window functions), as an oracle
// independent of the report's C++ statistics.
std::optional< double > sql_quantile( connection& db, const std::string& column, const std::string& filter, const std::vector< std::string >& parameters, double p )
{
   const std::string usable = "typeof(r.\"" + column + "\") IN ('integer', 'real') AND abs(r.\"" + column + "\") < 1.7e308";
   const std::string sql =
      "WITH v AS (SELECT r.\"" + column + "\" AS x " + filter + " AND " + usable + "), "
      "o AS (SELECT x, ROW_NUMBER() OVER (ORDER BY x) - 1 AS i FROM v), "
      "h AS (SELECT (COUNT(*) - 1) * " + std::to_string( p ) + " AS h, COUNT(*) AS n FROM v) "
      "SELECT lo.x + (h.h - CAST(h.h AS INTEGER)) * (hi.x - lo.x) FROM h "
      "JOIN o lo ON lo.i = CAST(h.h AS INTEGER) JOIN o hi ON hi.i = MIN(CAST(h.h AS INTEGER) + 1, h.n - 1) WHERE h.n > 0";
   const auto value = db.scalar( sql, parameters );
   if( !value ) {
      return std::nullopt;
   }
   return std::stod( *value );
}

void expect_close( const std::string& what, const std::string& reported, double expected )
{
   const double value = std::stod( reported );
   EXPECT_NEAR( value, expected, 1e-12 * std::max( 1.0, std::fabs( expected ) ) ) << what;
}

class ReportNumbers : public ::testing::TestWithParam< source > {};

TEST_P( ReportNumbers, SummaryMatchesSqlAndHtmlIsWellFormed )
{
   if( !benchlog::test::have_shared_corpus() ) {
      GTEST_SKIP() << "shared corpus absent";
   }
   const source& s = GetParam();
   temp_dir tmp;
   fs::path db_path;
   if( !s.logs.empty() ) {
      db_path = tmp / "reference.db";
      if( !reference_database( corpus_files( s.logs ), db_path ) ) {
         GTEST_SKIP() << "ompl_benchmark_statistics or the logs are absent";
      }
   }
   else {
      db_path = benchlog::test::shared_dir() / "corpus" / s.database;
      if( !fs::exists( db_path ) ) {
         GTEST_SKIP() << db_path << " absent";
      }
   }
   const std::string html = report_string( db_path );
   expect_well_formed( html, tmp.path() );

   connection db( db_path, true );
   // ?1 is the section's experiment ids ("3,5"): experiments that share a name but not
   // their identity (time limit, host, ...) are sections of their own.
   const std::string filter =
      "FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid "
      "WHERE instr(',' || ?1 || ',', ',' || e.id || ',') > 0 AND IFNULL(e.version, '') = ?2 "
      "AND (p.name = ?3 OR (substr(p.name, 1, 10) = 'geometric_' AND substr(p.name, 11) = ?3) OR (substr(p.name, 1, 8) = 'control_' AND substr(p.name, 9) = ?3))";
   const bool has_length = db.scalar( "SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'solution_length'" ) == std::optional< std::string >( "1" );
   const bool has_simplified = db.scalar( "SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'simplified_solution_length'" ) == std::optional< std::string >( "1" );

   const auto rows = summary_rows( html );
   ASSERT_FALSE( rows.empty() );
   std::set< std::pair< std::string, std::string > > reported;
   for( const auto& row : rows ) {
      const std::string& planner = row.data.at( "planner" );
      SCOPED_TRACE( row.experiment + " / " + planner );
      reported.emplace( row.experiment, planner );
      const std::vector< std::string > parameters = { row.experiment_ids, row.version, planner };
      const auto runs = db.scalar( "SELECT COUNT(*) " + filter, parameters );
      ASSERT_TRUE( runs );
      EXPECT_EQ( row.data.at( "runs" ), *runs );
      // MoveIt 2 writes the words true/false: they count as 1/0.
      const auto solved = db.scalar( "SELECT SUM(CASE WHEN typeof(r.solved) IN ('integer', 'real') THEN r.solved <> 0 WHEN lower(trim(r.solved)) = 'true' THEN 1 ELSE 0 END) " + filter, parameters );
      ASSERT_TRUE( solved );
      EXPECT_EQ( row.data.at( "solved" ), *solved );
      expect_close( "solved %", row.data.at( "solved-percent" ), 100.0 * std::stod( *solved ) / std::stod( *runs ) );
      for( const auto& [ key, column, present ] : { std::tuple( "time", "time", true ), std::tuple( "length", "solution_length", has_length ), std::tuple( "simplified", "simplified_solution_length", has_simplified ) } ) {
         if( !present ) {
            EXPECT_EQ( row.data.count( std::string( key ) + "-n" ), 0u );
            continue;
         }
         const auto n = db.scalar( "SELECT COUNT(*) " + filter + " AND typeof(r.\"" + column + "\") IN ('integer', 'real') AND abs(r.\"" + column + "\") < 1.7e308", parameters );
         ASSERT_TRUE( n );
         EXPECT_EQ( row.data.at( std::string( key ) + "-n" ), *n ) << column;
         if( *n == "0" ) {
            EXPECT_EQ( row.data.count( std::string( key ) + "-median" ), 0u );
            continue;
         }
         for( const auto& [ stat, p ] : { std::pair( "q1", 0.25 ), std::pair( "median", 0.5 ), std::pair( "q3", 0.75 ) } ) {
            const auto expected = sql_quantile( db, column, filter, parameters, p );
            ASSERT_TRUE( expected );
            expect_close( std::string( column ) + " " + stat, row.data.at( std::string( key ) + "-" + stat ), *expected );
         }
      }
   }
   // Every (section, planner) with runs in the newest version has a row, and no other.
   std::set< std::pair< std::string, std::string > > expected;
   std::map< std::string, std::string > sections;   // ids -> version
   for( const auto& row : rows ) {
      sections.emplace( row.experiment_ids, row.version );
   }
   for( const auto& [ ids, version ] : sections ) {
      for( const auto& r : db.query( "SELECT DISTINCT CASE WHEN substr(p.name, 1, 10) = 'geometric_' AND length(p.name) > 10 THEN substr(p.name, 11) WHEN substr(p.name, 1, 8) = 'control_' AND length(p.name) > 8 THEN substr(p.name, 9) ELSE p.name END "
                                     "FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid WHERE instr(',' || ?1 || ',', ',' || e.id || ',') > 0 AND IFNULL(e.version, '') = ?2",
                                     { ids, version } ) ) {
         const auto label = std::find_if( rows.begin(), rows.end(), [ & ]( const summary_row& x ) { return x.experiment_ids == ids; } )->experiment;
         expected.emplace( label, *r[ 0 ] );
      }
   }
   EXPECT_EQ( reported, expected );
   // The sections partition the experiments with runs: each in one section, and a
   // section's experiments all of one name.
   std::map< std::string, int > sections_of;
   for( const auto& section : sections ) {
      std::set< std::string > names;
      std::string ids = section.first;
      for( std::size_t at = 0; at <= ids.size(); ) {
         const std::size_t end = std::min( ids.find( ',', at ), ids.size() );
         const std::string id = ids.substr( at, end - at );
         ++sections_of[ id ];
         names.insert( db.scalar( "SELECT IFNULL(name, '') FROM experiments WHERE id = ?1", { id } ).value_or( "?" ) );
         at = end + 1;
      }
      EXPECT_EQ( names.size(), 1u ) << "section of experiments " << ids;
   }
   for( const auto& r : db.query( "SELECT e.id FROM experiments e WHERE EXISTS (SELECT 1 FROM runs r WHERE r.experimentid = e.id)" ) ) {
      EXPECT_EQ( sections_of[ *r[ 0 ] ], 1 ) << "experiment " << *r[ 0 ] << " in one section";
   }
}

INSTANTIATE_TEST_SUITE_P( Corpus, ReportNumbers,
                          ::testing::Values( source{ "ompl_1_5_2", { "dialects/ompl-1.5.2.log" }, "" },
                                             source{ "moveit1", { "dialects/moveit1.log" }, "" },
                                             source{ "edge_zero_runs", { "dialects/edge_zero_runs.log" }, "" },
                                             source{ "ivancist_progress", { "ivancist__*" }, "" },
                                             source{ "coma6440_control", { "coma6440__*" }, "" },
                                             source{ "nlspector_control", { "nlspector__*" }, "" },
                                             source{ "frapis23", { "FraPis23__*" }, "" },
                                             source{ "ipa_moveit1", { "ipa-mjp__*" }, "" },
                                             source{ "maaliiik_moveit2_words", {}, "public-db/Maaliiik__interbotix_arm_project__benchmark.db" },
                                             source{ "maaliiik_24_states", {}, "public-db/Maaliiik__interbotix_arm_project__src__emse_rx150_benchmarks__data__benchmark_24_states.db" },
                                             source{ "mobmonrob_moveit1", {}, "public-db/MobMonRob__path_planning_master_thesis__benchmark.db" },
                                             source{ "freeyyc_ompl_1_3_2", {}, "public-db/freeyyc__OMPL_QT_Integration__databaseRRTPassoCercado.db" } ),
                          []( const auto& test_info ) { return test_info.param.name; } );

}  // namespace
}  // namespace benchlog::report::test
