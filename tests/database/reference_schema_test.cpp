// benchlog/reference_schema.hpp: its DDL declares exactly its tables and fixed
// columns, the database layer creates that DDL, and the naming rules and the
// version text invert.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <memory>
#include <string>
#include <vector>

#include "benchlog/reference_schema.hpp"
#include "benchlog/sqlite.hpp"

namespace {

namespace rs = benchlog::reference_schema;

using handle = std::unique_ptr< sqlite3, decltype( &sqlite3_close ) >;

handle memory_database()
{
   sqlite3* db = nullptr;
   EXPECT_EQ( sqlite3_open( ":memory:", &db ), SQLITE_OK );
   return handle( db, &sqlite3_close );
}

std::vector< std::vector< std::string > > rows( sqlite3* db, const std::string& sql )
{
   sqlite3_stmt* s = nullptr;
   EXPECT_EQ( sqlite3_prepare_v2( db, sql.c_str(), -1, &s, nullptr ), SQLITE_OK ) << sqlite3_errmsg( db );
   std::vector< std::vector< std::string > > out;
   while( s != nullptr && sqlite3_step( s ) == SQLITE_ROW ) {
      std::vector< std::string > row;
      for( int k = 0; k < sqlite3_column_count( s ); ++k ) {
         const auto* text = sqlite3_column_text( s, k );
         row.emplace_back( text != nullptr ? reinterpret_cast< const char* >( text ) : "" );
      }
      out.push_back( std::move( row ) );
   }
   sqlite3_finalize( s );
   return out;
}

TEST( ReferenceSchema, DdlDeclaresTheTablesAndFixedColumns )
{
   const handle db = memory_database();
   ASSERT_EQ( sqlite3_exec( db.get(), rs::ddl, nullptr, nullptr, nullptr ), SQLITE_OK ) << sqlite3_errmsg( db.get() );
   std::vector< std::string > names;
   for( const auto& row : rows( db.get(), "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY rowid" ) ) {
      names.push_back( row[ 0 ] );
   }
   ASSERT_EQ( names.size(), std::size( rs::tables ) );
   for( std::size_t t = 0; t < names.size(); ++t ) {
      EXPECT_EQ( names[ t ], rs::tables[ t ].name );
      const auto columns = rows( db.get(), std::string( "PRAGMA table_info(" ) + rs::tables[ t ].name + ")" );
      ASSERT_EQ( columns.size(), rs::tables[ t ].size() ) << names[ t ];
      for( std::size_t k = 0; k < columns.size(); ++k ) {
         EXPECT_EQ( columns[ k ][ 1 ], rs::tables[ t ][ k ].name ) << names[ t ];
         EXPECT_EQ( columns[ k ][ 2 ], rs::tables[ t ][ k ].declared_type ) << names[ t ] << "." << columns[ k ][ 1 ];
         // The kind is what the declared type means; DATETIME holds text.
         const benchlog::value_kind declared = benchlog::kind_of_type( rs::tables[ t ][ k ].declared_type );
         EXPECT_EQ( rs::tables[ t ][ k ].kind, declared == benchlog::value_kind::unknown ? benchlog::value_kind::text : declared ) << columns[ k ][ 1 ];
      }
   }
   EXPECT_EQ( rs::experiments.size(), 12u );
}

TEST( ReferenceSchema, TheDatabaseLayerCreatesTheDdl )
{
   const handle db = memory_database();
   benchlog::sqlite::create_schema( db.get() );
   const handle reference = memory_database();
   ASSERT_EQ( sqlite3_exec( reference.get(), rs::ddl, nullptr, nullptr, nullptr ), SQLITE_OK );
   for( const auto& t : rs::tables ) {
      const std::string sql = std::string( "SELECT sql FROM sqlite_master WHERE name = '" ) + t.name + "'";
      EXPECT_EQ( rows( db.get(), sql ), rows( reference.get(), sql ) ) << t.name;
   }
}

TEST( ReferenceSchema, NamingRulesAndTheirInverse )
{
   for( const char* name : { "time", "solution length", "a b c", "x1 y2 z3" } ) {
      EXPECT_EQ( rs::run_property_name( benchlog::run_column_name( name ) ), name );
   }
   // Both spellings name one column.
   EXPECT_EQ( benchlog::run_column_name( rs::run_property_name( "best_cost" ) ), "best_cost" );
   EXPECT_EQ( benchlog::run_column_name( "solution length" ), "solution_length" );
   EXPECT_EQ( rs::run_property_name( "solution_length" ), "solution length" );
   EXPECT_EQ( rs::run_property_name( "_hidden" ), "_hidden" );
   EXPECT_EQ( rs::run_property_name( "a__b" ), "a__b" );
   EXPECT_EQ( rs::run_property_name( "tail_" ), "tail_" );
   EXPECT_EQ( rs::run_property_name( "" ), "" );
   EXPECT_EQ( benchlog::experiment_column_name( "n - k" ), "n_k" );
   EXPECT_EQ( benchlog::experiment_column_name( "wall height" ), "wallheight" );
}

TEST( ReferenceSchema, VersionTextBothWays )
{
   EXPECT_STREQ( rs::no_version, "OMPL 0.0.0" );
   EXPECT_EQ( rs::version_text( "OMPL", "1.6.0" ), "OMPL 1.6.0" );
   const auto p = rs::parse_version_text( rs::version_text( "MoveIt", "2.5.4" ) );
   EXPECT_EQ( p.library, "MoveIt" );
   EXPECT_EQ( p.version, "2.5.4" );
   // "OMPL version": the reference's reading of a version line without a number.
   EXPECT_EQ( rs::parse_version_text( "OMPL version" ).version, "" );
   EXPECT_EQ( rs::parse_version_text( "OMPL version" ).library, "OMPL" );
   EXPECT_EQ( rs::parse_version_text( rs::no_version ).library, "OMPL" );
   EXPECT_EQ( rs::parse_version_text( rs::no_version ).version, "0.0.0" );
   EXPECT_EQ( rs::parse_version_text( "alone" ).library, "alone" );
   EXPECT_EQ( rs::parse_version_text( "alone" ).version, "" );
}

}  // namespace
