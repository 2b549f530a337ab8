// The real databases of ../shared/corpus/public-db (copied to a temporary folder
// first): every run survives with its values, the copies of all_experiments go,
// Planner Arena's reader works, a second migration changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "benchlog/migrate.hpp"
#include "db_util.hpp"

namespace benchlog::test {
namespace {

namespace m = benchlog::migrate;

struct known_database {
   const char* file;
   m::layout layout;
   long long experiments_after;
   long long runs_before;
   long long runs_after;
};

// From SOURCES.md of the corpus and the databases themselves.
const known_database known[] = {
   { "Maaliiik__interbotix_arm_project__benchmark.db", m::layout::moveit_script, 6, 1080, 540 },
   { "Maaliiik__interbotix_arm_project__src__emse_rx150_benchmarks__data__benchmark_24_states.db", m::layout::moveit_script, 24, 4320, 2160 },
   { "MobMonRob__path_planning_master_thesis__benchmark.db", m::layout::moveit_script, 1, 400, 200 },
   { "davetcoleman__pr2_benchmarking__results__benchmark.db", m::layout::moveit_legacy, 2, 240, 240 },
   { "freeyyc__OMPL_QT_Integration__databaseRRTPassoCercado.db", m::layout::ompl_1_x, 1, 200, 200 },
};

// Runs as "experimentid plannerid col=value ..." keyed by id, booleans as MoveIt
// 2 meant them; all_experiments runs left out.
std::map< std::string, std::string > runs_of_five_tables( db& d, std::set< std::string >& boolean_columns )
{
   std::map< std::string, std::string > out;
   const auto columns = d.columns( "runs" );
   for( const auto& c : columns ) {
      if( c.second == "BOOLEAN" ) {
         boolean_columns.insert( c.first );
      }
   }
   for( const auto& r : d.rows( "SELECT * FROM runs WHERE experimentid NOT IN (SELECT id FROM experiments WHERE name = 'all_experiments') ORDER BY id" ) ) {
      std::string text;
      for( std::size_t i = 1; i < r.size(); ++i ) {
         std::string v = r[ i ];
         if( boolean_columns.count( columns[ i ].first ) != 0 ) {
            v = v == "t:true" ? "i:1" : ( v == "t:false" ? "i:0" : v );
         }
         text += " " + columns[ i ].first + "=" + v;
      }
      out[ r[ 0 ] ] = text;
   }
   return out;
}

TEST( migrate_corpus, every_public_database )
{
   const auto files = public_databases();
   if( files.empty() ) {
      GTEST_SKIP() << "no corpus at " << ( shared_dir() / "corpus" / "public-db" );
   }
   std::size_t seen = 0;
   for( const auto& source : files ) {
      SCOPED_TRACE( source.filename().string() );
      const known_database* k = nullptr;
      for( const auto& entry : known ) {
         if( source.filename() == entry.file ) {
            k = &entry;
         }
      }
      memory_dir dir;
      const auto path = dir / source.filename().string();
      fs::copy_file( source, path );
      fs::permissions( path, fs::perms::owner_read | fs::perms::owner_write );

      const m::detected_layout before = m::detect_file( path.string() );
      EXPECT_NE( before.kind, m::layout::unknown );
      std::set< std::string > booleans;
      std::map< std::string, std::string > runs_before;
      std::map< std::string, std::string > experiments_before;
      long long all_experiment_runs = 0;
      {
         db d( path, true );
         if( before.kind == m::layout::moveit_legacy ) {
            // Compared as multisets of (experiment, planner, values by column name).
            for( const auto& t : d.rows( "SELECT name FROM sqlite_master WHERE type = 'table' AND name LIKE 'planner\\_%' ESCAPE '\\'" ) ) {
               const std::string table = t[ 0 ].substr( 2 );
               const auto columns = d.columns( table );
               std::size_t i = 0;
               for( const auto& r : d.rows( "SELECT * FROM \"" + table + "\"" ) ) {
                  std::vector< std::string > cells;
                  for( std::size_t c = 0; c < r.size(); ++c ) {
                     cells.push_back( columns[ c ].first + "=" + r[ c ] );
                  }
                  std::sort( cells.begin(), cells.end() );
                  std::string text;
                  for( const auto& c : cells ) {
                     text += " " + c;
                  }
                  runs_before[ text + " #" + std::to_string( i++ ) ] = text;
               }
            }
         }
         else {
            runs_before = runs_of_five_tables( d, booleans );
            all_experiment_runs = d.count( "SELECT count(*) FROM runs WHERE experimentid IN (SELECT id FROM experiments WHERE name = 'all_experiments')" );
            for( const auto& r : d.rows( "SELECT id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, setup FROM experiments WHERE name <> 'all_experiments'" ) ) {
               std::string text;
               for( const auto& v : r ) {
                  text += " " + v;
               }
               experiments_before[ r[ 0 ] ] = text;
            }
         }
      }

      const m::report r = m::migrate_file( path.string() );
      EXPECT_TRUE( r.changed() );
      EXPECT_EQ( m::detect_file( path.string() ).kind, m::layout::benchlog );
      expect_planner_arena_reads( path );

      db d( path, true );
      if( before.kind == m::layout::moveit_legacy ) {
         std::multiset< std::string > expected;
         for( const auto& [ key, text ] : runs_before ) {
            expected.insert( text );
         }
         std::multiset< std::string > actual;
         const auto columns = d.columns( "runs" );
         for( const auto& row : d.rows( "SELECT * FROM runs" ) ) {
            std::vector< std::string > cells;
            for( std::size_t c = 1; c < row.size(); ++c ) {
               cells.push_back( columns[ c ].first + "=" + row[ c ] );
            }
            std::sort( cells.begin(), cells.end() );
            std::string text;
            for( const auto& c : cells ) {
               text += " " + c;
            }
            actual.insert( text );
         }
         EXPECT_EQ( actual, expected );
      }
      else {
         std::set< std::string > unused;
         const auto runs_after = runs_of_five_tables( d, unused );
         EXPECT_EQ( runs_after, runs_before );   // same ids, same values (booleans as 1/0)
         EXPECT_EQ( d.count( "SELECT count(*) FROM experiments WHERE name = 'all_experiments'" ), 0 );
         for( const auto& row : d.rows( "SELECT id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, setup FROM experiments" ) ) {
            std::string text;
            for( const auto& v : row ) {
               text += " " + v;
            }
            EXPECT_EQ( text, experiments_before[ row[ 0 ] ] );
         }
         EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ) + all_experiment_runs, static_cast< long long >( runs_before.size() ) + all_experiment_runs );
      }
      if( k != nullptr ) {
         ++seen;
         EXPECT_EQ( before.kind, k->layout );
         EXPECT_EQ( d.count( "SELECT count(*) FROM experiments" ), k->experiments_after );
         EXPECT_EQ( d.count( "SELECT count(*) FROM runs" ), k->runs_after );
         EXPECT_EQ( static_cast< long long >( runs_before.size() ) + all_experiment_runs, k->runs_before );
      }
      // MoveIt 2's success rates were 0% before; now they are what the runs say.
      if( !booleans.empty() && d.count( "SELECT count(*) FROM runs WHERE solved = 1" ) > 0 ) {
         EXPECT_GT( d.count( "SELECT count(*) FROM bestPlannerConfigs WHERE avg_solved > 0" ), 0 );
      }

      const std::string migrated = read_bytes( path );
      EXPECT_FALSE( m::migrate_file( path.string() ).changed() );
      EXPECT_EQ( read_bytes( path ), migrated );
   }
   if( seen < std::size( known ) ) {
      std::cerr << "note: " << seen << " of the " << std::size( known ) << " known corpus databases present\n";
   }
}

}  // namespace
}  // namespace benchlog::test
