// What a database holds, for `benchlog info`, read without changing it.
#include <sqlite3.h>

#include <map>

#include "internal.hpp"

namespace benchlog::migrate {

using namespace detail;

namespace {

bool has_five_tables( layout l )
{
   return l == layout::ompl_pre_1_0 || l == layout::ompl_1_x || l == layout::moveit_script || l == layout::ompl_reference || l == layout::benchlog;
}

std::map< std::int64_t, std::size_t > counts_by( sqlite3* db, const std::string& table, const char* column, std::map< std::int64_t, std::size_t > into = {} )
{
   statement s( db, std::string( "SELECT " ) + column + ", count(*) FROM main." + quote( table ) + " WHERE " + column + " IS NOT NULL GROUP BY " + column );
   while( s.step() ) {
      into[ s.int64( 0 ) ] += std::size_t( s.int64( 1 ) );
   }
   return into;
}

std::vector< database_summary::column > properties_of( const std::vector< column_info >& columns, std::size_t skip, const std::vector< column_info >& exclude = {} )
{
   std::vector< database_summary::column > out;
   for( std::size_t i = skip; i < columns.size(); ++i ) {
      if( !contains_column( exclude, columns[ i ].name ) ) {
         out.push_back( { columns[ i ].name, columns[ i ].type, {} } );
      }
   }
   return out;
}

void read_experiments( sqlite3* db, database_summary& s, const std::map< std::int64_t, std::size_t >& runs )
{
   const auto columns = table_columns( db, "experiments" );
   const std::string version = contains_column( columns, "version" ) ? "version" : "NULL";
   statement e( db, "SELECT id, name, " + version + ", date FROM main.experiments ORDER BY id" );
   while( e.step() ) {
      const auto it = runs.find( e.int64( 0 ) );
      s.experiments.push_back( { e.int64( 0 ), e.text( 1 ), e.text( 2 ), e.text( 3 ), it == runs.end() ? 0 : it->second } );
   }
   s.experiment_properties = properties_of( columns, 0, current().experiments );
}

void read_planners( sqlite3* db, database_summary& s, const std::string& table, const char* name_column, const std::map< std::int64_t, std::size_t >& runs )
{
   statement p( db, std::string( "SELECT id, " ) + name_column + " FROM main." + quote( table ) + " ORDER BY id" );
   while( p.step() ) {
      const auto it = runs.find( p.int64( 0 ) );
      s.planners.push_back( { p.int64( 0 ), p.text( 1 ), it == runs.end() ? 0 : it->second } );
   }
}

}  // namespace

database_summary summarize_file( const std::string& path, const options& opts )
try {
   database_summary s;
   {
      const connection db = open_database( path, open_mode::read_only );
      sqlite3* d = db.get();
      s.layout = detect( d );
      s.tables = table_names( d );
      s.migrations = history( d );
      if( has_five_tables( s.layout.kind ) ) {
         read_experiments( d, s, counts_by( d, "runs", "experimentid" ) );
         read_planners( d, s, "plannerConfigs", "name", counts_by( d, "runs", "plannerid" ) );
         s.runs = std::size_t( query_int( d, "SELECT count(*) FROM main.runs" ) );
         s.progress = std::size_t( query_int( d, "SELECT count(*) FROM main.progress" ) );
         s.run_properties = properties_of( table_columns( d, "runs" ), 3 );
         s.progress_properties = properties_of( table_columns( d, "progress" ), 2 );
         statement e( d, "SELECT name, count(*) FROM main.enums GROUP BY name ORDER BY min(rowid)" );
         while( e.step() ) {
            s.enums.push_back( e.text( 0 ) + " (" + std::to_string( e.int64( 1 ) ) + " values)" );
         }
      }
      else if( s.layout.kind == layout::moveit_legacy || s.layout.kind == layout::ompl_per_planner ) {
         const std::string config = s.layout.kind == layout::moveit_legacy ? "known_planner_configs" : "planner_configs";
         std::map< std::int64_t, std::size_t > by_experiment;
         std::map< std::int64_t, std::size_t > by_planner;
         std::vector< column_info > properties;
         for( const auto& t : s.tables ) {
            if( t.size() > 8 && iequals( std::string_view( t ).substr( 0, 8 ), "planner_" ) && !iequals( t, "planner_configs" ) ) {
               const auto columns = table_columns( d, t );
               if( !contains_column( columns, "experimentid" ) || !contains_column( columns, "plannerid" ) ) {
                  continue;
               }
               by_experiment = counts_by( d, t, "experimentid", by_experiment );
               by_planner = counts_by( d, t, "plannerid", by_planner );
               s.runs += std::size_t( query_int( d, "SELECT count(*) FROM main." + quote( t ) ) );
               for( const auto& c : columns ) {
                  if( !iequals( c.name, "runid" ) && !iequals( c.name, "experimentid" ) && !iequals( c.name, "plannerid" ) && !contains_column( properties, c.name ) ) {
                     properties.push_back( c );
                  }
               }
            }
            else if( t.size() > 17 && iequals( std::string_view( t ).substr( t.size() - 17 ), "_planner_progress" ) ) {
               s.progress += std::size_t( query_int( d, "SELECT count(*) FROM main." + quote( t ) ) );
            }
         }
         read_experiments( d, s, by_experiment );
         read_planners( d, s, config, "planner_name", by_planner );
         s.run_properties = properties_of( properties, 0 );
      }
   }
   if( s.layout.kind != layout::unknown && s.layout.kind != layout::benchlog_newer && s.layout.kind != layout::benchlog ) {
      try {
         s.plan = check_file( path, opts );
      }
      catch( const error& e ) {
         s.plan_error = e.what();
      }
   }
   else {
      s.plan.before = s.layout;
   }
   return s;
}
catch( ... ) {
   rethrow( "" );
}

}  // namespace benchlog::migrate
