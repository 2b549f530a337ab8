// The connection settings, the layout (spec/database.md) and the reference's views.
#include <sqlite3.h>

#include <string>

#include "benchlog/reference_schema.hpp"
#include "benchlog/sqlite.hpp"
#include "detail.hpp"

namespace benchlog::sqlite {

namespace {

// ompl_benchmark_statistics' own DDL, byte for byte: SQLite keeps the text in
// sqlite_master, and tools compare it.
constexpr const char* reference_tables = reference_schema::ddl;

// Layout 1: the content hashes of merged logs. Deleting an experiment forgets its
// log, so that the log can be merged again.
constexpr const char* logs_table =
   "CREATE TABLE IF NOT EXISTS benchlog_logs\n"
   "        (hash TEXT PRIMARY KEY, file TEXT, merged_at TEXT, experimentid INTEGER,\n"
   "        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE)";

// The reference's view SQL (computeViews), including its line breaks and indentation.
constexpr const char* select_moveit =
   "SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,\n"
   "            solved, total_time\n"
   "            FROM plannerConfigs INNER JOIN experiments INNER JOIN runs\n"
   "            ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid";
constexpr const char* select_simplified =
   "SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,\n"
   "            solved, time + simplification_time AS total_time\n"
   "            FROM plannerConfigs INNER JOIN experiments INNER JOIN runs\n"
   "            ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid";
constexpr const char* select_time =
   "SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,\n"
   "            solved, time AS total_time\n"
   "            FROM plannerConfigs INNER JOIN experiments INNER JOIN runs\n"
   "            ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid";

std::string per_experiment_view( const std::string& s0 )
{
   const std::string s1 = "SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,\n"
                          "        AVG(total_time) AS avg_total_time\n"
                          "        FROM (" + s0 + ") GROUP BY plannerid, experimentid";
   return "SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time\n"
          "        FROM (" + s1 + ") GROUP BY plannerName, experimentid ORDER BY avg_solved DESC,\n"
          "        avg_total_time ASC";
}

std::string overall_view( const std::string& s0 )
{
   const std::string s1 = "SELECT plannerid, plannerName, AVG(solved) AS avg_solved,\n"
                          "        AVG(total_time) AS avg_total_time\n"
                          "        FROM (" + s0 + ") GROUP BY plannerid";
   return "SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time\n"
          "        FROM (" + s1 + ") GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC";
}

}  // namespace

int layout_version( sqlite3* db )
{
   statement s( db, "PRAGMA user_version" );
   return s.step() ? int( s.int64( 0 ) ) : 0;
}

bool has_reference_tables( sqlite3* db )
{
   for( const char* t : { "experiments", "plannerConfigs", "enums", "runs", "progress" } ) {
      if( !has_table( db, t ) ) {
         return false;
      }
   }
   return true;
}

void create_schema( sqlite3* db )
{
   const int version = layout_version( db );
   if( version > current_layout_version ) {
      throw error( "the database has layout " + std::to_string( version ) + ", newer than the layout " + std::to_string( current_layout_version ) + " this benchlog writes: use a newer benchlog", SQLITE_MISUSE );
   }
   exec( db, reference_tables );
   exec( db, logs_table );
   if( version < current_layout_version ) {
      exec( db, "PRAGMA user_version = " + std::to_string( current_layout_version ) );
   }
}

void create_views( sqlite3* db )
{
   bool time = false;
   bool simplification_time = false;
   bool total_time = false;
   {
      statement s( db, "SELECT name FROM pragma_table_info('runs')" );
      while( s.step() ) {
         const std::string column = s.text( 0 );
         time = time || detail::iequals( column, "time" );
         simplification_time = simplification_time || detail::iequals( column, "simplification_time" );
         total_time = total_time || detail::iequals( column, "total_time" );
      }
   }
   const std::string s0 = ( !time && total_time ) ? select_moveit : ( simplification_time ? select_simplified : select_time );
   const std::string per_experiment = per_experiment_view( s0 );
   const std::string overall = overall_view( s0 );
   // Views already as wanted stay: a schema change makes every prepared statement
   // of every connection prepare itself again.
   {
      int current = 0;
      statement s( db, "SELECT name, sql FROM sqlite_master WHERE type = 'view' AND name IN ('bestPlannerConfigsPerExperiment', 'bestPlannerConfigs')" );
      while( s.step() ) {
         const std::string name = s.text( 0 );
         const std::string& body = name == "bestPlannerConfigs" ? overall : per_experiment;
         current += s.text( 1 ) == "CREATE VIEW " + name + " AS " + body ? 1 : 0;
      }
      if( current == 2 ) {
         return;
      }
   }
   exec( db, "DROP VIEW IF EXISTS bestPlannerConfigsPerExperiment" );
   exec( db, "CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS " + per_experiment );
   exec( db, "DROP VIEW IF EXISTS bestPlannerConfigs" );
   exec( db, "CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS " + overall );
}

}  // namespace benchlog::sqlite
