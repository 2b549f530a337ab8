// What `benchlog info` shows of a PostgreSQL database.
#include "benchlog/reference_schema.hpp"
#include "detail.hpp"

namespace benchlog::postgres {

database_summary summarize( connection& conn )
{
   PGconn* c = conn.get();
   database_summary s;
   const char* version = PQparameterStatus( c, "server_version" );
   s.server_version = version != nullptr ? version : "";
   s.database = conn.display();
   s.layout = layout_version( conn );
   const auto experiment_columns = table_columns( conn, storage::table::experiments );
   if( experiment_columns.empty() ) {
      return s;   // not a benchmark database (yet)
   }
   // The columns after the table's fixed ones.
   const auto after = []( const std::vector< column >& columns, const reference_schema::table& fixed ) {
      std::vector< database_summary::column > out;
      for( std::size_t k = fixed.size(); k < columns.size(); ++k ) {
         out.push_back( { columns[ k ].name, columns[ k ].declared_type, columns[ k ].pg_type } );
      }
      return out;
   };
   s.experiment_properties = after( experiment_columns, reference_schema::experiments );
   s.run_properties = after( table_columns( conn, storage::table::runs ), reference_schema::runs );
   s.progress_properties = after( table_columns( conn, storage::table::progress ), reference_schema::progress );
   detail::exec( c, "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY" );
   try {
      {
         const auto r = detail::exec( c, "SELECT e.\"id\", coalesce(e.\"name\", ''), coalesce(e.\"version\", ''), coalesce(e.\"date\", ''), "
                                         "(SELECT count(*) FROM \"runs\" r WHERE r.\"experimentid\" = e.\"id\") FROM \"experiments\" e ORDER BY e.\"id\"",
                                      PGRES_TUPLES_OK );
         for( int i = 0; i < r.rows(); ++i ) {
            s.experiments.push_back( { r.integer( i, 0 ), std::string( r.text( i, 1 ) ), std::string( r.text( i, 2 ) ), std::string( r.text( i, 3 ) ), std::uint64_t( r.integer( i, 4 ) ) } );
         }
      }
      {
         const auto r = detail::exec( c, "SELECT p.\"id\", p.\"name\", count(r.\"id\") FROM \"plannerConfigs\" p LEFT JOIN \"runs\" r ON r.\"plannerid\" = p.\"id\" GROUP BY p.\"id\", p.\"name\" ORDER BY p.\"id\"", PGRES_TUPLES_OK );
         for( int i = 0; i < r.rows(); ++i ) {
            s.planners.push_back( { r.integer( i, 0 ), std::string( r.text( i, 1 ) ), std::uint64_t( r.integer( i, 2 ) ) } );
         }
      }
      const auto r = detail::exec( c, "SELECT (SELECT count(*) FROM \"runs\"), (SELECT count(*) FROM \"progress\"), "
                                      "(SELECT count(*) FROM \"benchlog_logs\" WHERE to_regclass('\"benchlog_logs\"') IS NOT NULL)",
                                   PGRES_TUPLES_OK );
      s.runs = std::uint64_t( r.integer( 0, 0 ) );
      s.progress = std::uint64_t( r.integer( 0, 1 ) );
      s.logs = std::uint64_t( r.integer( 0, 2 ) );
      detail::exec( c, "COMMIT" );
   }
   catch( ... ) {
      detail::rollback( c );
      throw;
   }
   return s;
}

}  // namespace benchlog::postgres
