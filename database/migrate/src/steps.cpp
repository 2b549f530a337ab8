// The migration steps (spec/database.md, "Layouts and migrations"). Each runs
// inside the transaction the runner opened, with foreign keys off, and returns
// what it changed.
#include <sqlite3.h>

#include <algorithm>
#include <map>

#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "benchlog/value.hpp"
#include "internal.hpp"

namespace benchlog::migrate::detail {

std::vector< schema_object > drop_views( sqlite3* db )
{
   std::vector< schema_object > saved = views( db );
   for( const auto& v : saved ) {
      exec( db, "DROP VIEW " + quote( v.name ) );
   }
   return saved;
}

namespace {

bool is_reference_view( const std::string& name )
{
   return iequals( name, "bestPlannerConfigsPerExperiment" ) || iequals( name, "bestPlannerConfigs" );
}

// True when a view's SELECT compiles against the current tables.
bool view_works( sqlite3* db, const std::string& name )
{
   sqlite3_stmt* s = nullptr;
   const std::string sql = "SELECT * FROM " + quote( name ) + " LIMIT 0";
   const int rc = sqlite3_prepare_v2( db, sql.c_str(), -1, &s, nullptr );
   sqlite3_finalize( s );
   return rc == SQLITE_OK;
}

}  // namespace

void restore_views( sqlite3* db, const std::vector< schema_object >& saved, bool verify, std::vector< std::string >& notes )
{
   for( const auto& v : saved ) {
      if( is_reference_view( v.name ) ) {
         continue;
      }
      exec( db, v.sql );
      if( verify && !view_works( db, v.name ) ) {
         exec( db, "DROP VIEW " + quote( v.name ) );
         notes.push_back( "view " + v.name + " dropped: it read tables of the old layout" );
      }
   }
}

std::int64_t sequence_of( sqlite3* db, const std::string& table )
{
   if( !has_table( db, "sqlite_sequence" ) ) {
      return 0;
   }
   statement s( db, "SELECT seq FROM main.sqlite_sequence WHERE name = ?1" );
   s.bind( 1, table );
   return s.step() ? s.int64( 0 ) : 0;
}

void set_sequence_at_least( sqlite3* db, const std::string& table, std::int64_t seq )
{
   if( seq <= sequence_of( db, table ) || !has_table( db, "sqlite_sequence" ) ) {
      return;
   }
   {
      statement u( db, "UPDATE main.sqlite_sequence SET seq = ?2 WHERE name = ?1" );
      u.bind( 1, table ).bind( 2, seq );
      u.step();
   }
   if( sqlite3_changes( db ) == 0 ) {
      statement i( db, "INSERT INTO main.sqlite_sequence (name, seq) VALUES (?1, ?2)" );
      i.bind( 1, table ).bind( 2, seq );
      i.step();
   }
}

namespace {

std::int64_t count_rows( sqlite3* db, const std::string& table )
{
   return query_int( db, "SELECT count(*) FROM " + quote( table ) );
}

std::string plural( std::int64_t n, const char* one, const char* many )
{
   return std::to_string( n ) + " " + ( n == 1 ? one : many );
}

bool starts_with( const std::string& s, std::string_view prefix )
{
   return s.size() >= prefix.size() && iequals( std::string_view( s ).substr( 0, prefix.size() ), prefix );
}

bool ends_with( const std::string& s, std::string_view suffix )
{
   return s.size() >= suffix.size() && iequals( std::string_view( s ).substr( s.size() - suffix.size() ), suffix );
}

// --- step 1 -----------------------------------------------------------------

struct planner_table {
   std::string name;
   std::string planner;   // the name without "planner_"
   std::vector< column_info > columns;
};

bool is_id_column( const std::string& name )
{
   return iequals( name, "runid" ) || iequals( name, "experimentid" ) || iequals( name, "plannerid" );
}

std::vector< std::string > per_planner_tables( step_context& ctx )
{
   sqlite3* db = ctx.db;
   const std::string config = has_table( db, "known_planner_configs" ) ? "known_planner_configs" : ( has_table( db, "planner_configs" ) ? "planner_configs" : "" );
   if( config.empty() || has_table( db, "runs" ) ) {
      return {};
   }
   std::vector< std::string > changes;
   const std::vector< std::string > tables = table_names( db );
   std::vector< planner_table > planners;
   std::vector< std::pair< std::string, std::size_t > > progress_tables;   // (table, index into planners)
   for( const auto& t : tables ) {
      if( !starts_with( t, "planner_" ) || iequals( t, "planner_configs" ) ) {
         continue;
      }
      auto columns = table_columns( db, t );
      if( contains_column( columns, "experimentid" ) && contains_column( columns, "plannerid" ) ) {
         planners.push_back( { t, t.substr( 8 ), std::move( columns ) } );
      }
   }
   for( const auto& t : tables ) {
      if( !ends_with( t, "_planner_progress" ) || !contains_column( table_columns( db, t ), "runid" ) ) {
         continue;
      }
      const std::string owner = "planner_" + t.substr( 0, t.size() - 17 );
      for( std::size_t k = 0; k < planners.size(); ++k ) {
         if( planners[ k ].name == owner ) {
            progress_tables.emplace_back( t, k );
         }
      }
   }

   const std::vector< schema_object > saved_views = drop_views( db );
   create_current_tables( db );

   // Planner configurations keep their ids: the planner tables refer to them.
   const std::int64_t configs = count_rows( db, config );
   exec( db, "INSERT INTO main.plannerConfigs (id, name, settings) SELECT id, planner_name, settings FROM main." + quote( config ) + " ORDER BY id" );
   set_sequence_at_least( db, "plannerConfigs", sequence_of( db, config ) );
   changes.push_back( config + " -> plannerConfigs (" + plural( configs, "configuration", "configurations" ) + ")" );

   // The run properties of every planner table, by name (SQLite's names are
   // case-insensitive; the first declared type wins, as in the reference), sorted
   // as the logs list them.
   std::vector< column_info > properties;
   for( const auto& p : planners ) {
      for( const auto& c : p.columns ) {
         if( !is_id_column( c.name ) && !contains_column( properties, c.name ) ) {
            properties.push_back( c );
         }
      }
   }
   std::sort( properties.begin(), properties.end(), []( const column_info& a, const column_info& b ) { return upper( a.name ) < upper( b.name ); } );
   for( const auto& c : properties ) {
      exec( db, "ALTER TABLE main.runs ADD COLUMN " + quote( c.name ) + " " + benchlog::storage::safe_type( c.type ) );
   }

   // New run ids in the order the reference would have given them: by
   // experiment, planner configuration, then as stored.
   exec( db, "CREATE TEMP TABLE benchlog_run_order (tbl INTEGER, rid INTEGER, e INTEGER, p INTEGER)" );
   exec( db, "CREATE TEMP TABLE benchlog_run_map (new_id INTEGER PRIMARY KEY, tbl INTEGER, old_rowid INTEGER, UNIQUE (tbl, old_rowid))" );
   for( std::size_t k = 0; k < planners.size(); ++k ) {
      exec( db, "INSERT INTO temp.benchlog_run_order SELECT " + std::to_string( k ) + ", rowid, experimentid, plannerid FROM main." + quote( planners[ k ].name ) );
   }
   exec( db, "INSERT INTO temp.benchlog_run_map (tbl, old_rowid) SELECT tbl, rid FROM temp.benchlog_run_order ORDER BY e, p, tbl, rid" );
   std::int64_t runs = 0;
   for( std::size_t k = 0; k < planners.size(); ++k ) {
      const auto& p = planners[ k ];
      std::string names = "id, experimentid, plannerid";
      std::string values = "m.new_id, t.experimentid, coalesce(t.plannerid, (SELECT id FROM main." + quote( config ) + " WHERE planner_name = ?1 ORDER BY id LIMIT 1))";
      for( const auto& c : p.columns ) {
         if( !is_id_column( c.name ) ) {
            names += ", " + quote( c.name );
            values += ", t." + quote( c.name );
         }
      }
      statement s( db, "INSERT INTO main.runs (" + names + ") SELECT " + values + " FROM main." + quote( p.name ) + " AS t JOIN temp.benchlog_run_map AS m ON m.tbl = " + std::to_string( k ) + " AND m.old_rowid = t.rowid" );
      s.bind( 1, p.planner );
      s.step();
      runs += sqlite3_changes( db );
   }
   changes.push_back( plural( std::int64_t( planners.size() ), "planner table", "planner tables" ) + " -> runs (" + plural( runs, "run", "runs" ) + ", " + plural( std::int64_t( properties.size() ), "property", "properties" ) + ")" );

   // OMPL 0.14's per-planner progress tables refer to their planner table's runid.
   if( !progress_tables.empty() ) {
      std::vector< column_info > progress_columns = table_columns( db, "progress" );
      std::int64_t rows = 0;
      std::int64_t copied = 0;
      for( const auto& [ table, k ] : progress_tables ) {
         const auto columns = table_columns( db, table );
         std::string names = "runid";
         std::string values = "m.new_id";
         for( const auto& c : columns ) {
            if( iequals( c.name, "runid" ) ) {
               continue;
            }
            if( !contains_column( progress_columns, c.name ) ) {
               exec( db, "ALTER TABLE main.progress ADD COLUMN " + quote( c.name ) + " " + benchlog::storage::safe_type( c.type ) );
               progress_columns.push_back( c );
            }
            names += ", " + quote( c.name );
            values += ", p." + quote( c.name );
         }
         rows += count_rows( db, table );
         exec( db, "INSERT OR IGNORE INTO main.progress (" + names + ") SELECT " + values + " FROM main." + quote( table ) + " AS p JOIN temp.benchlog_run_map AS m ON m.tbl = " + std::to_string( k ) + " AND m.old_rowid = p.runid ORDER BY p.rowid" );
         copied += sqlite3_changes( db );
      }
      std::string change = plural( std::int64_t( progress_tables.size() ), "progress table", "progress tables" ) + " -> progress (" + plural( copied, "row", "rows" );
      if( rows > copied ) {
         change += ", " + std::to_string( rows - copied ) + " dropped: a duplicate (run, time) or a run that does not exist";
      }
      changes.push_back( change + ")" );
   }

   for( const auto& [ table, k ] : progress_tables ) {
      exec( db, "DROP TABLE main." + quote( table ) );
   }
   for( const auto& p : planners ) {
      exec( db, "DROP TABLE main." + quote( p.name ) );
   }
   exec( db, "DROP TABLE main." + quote( config ) );
   exec( db, "DROP TABLE temp.benchlog_run_order" );
   exec( db, "DROP TABLE temp.benchlog_run_map" );
   restore_views( db, saved_views, true, ctx.notes );
   return changes;
}

// --- step 2 -----------------------------------------------------------------

std::vector< std::string > experiment_columns( step_context& ctx )
{
   sqlite3* db = ctx.db;
   if( !has_table( db, "experiments" ) ) {
      return {};   // an empty database: the last step creates the tables
   }
   const auto& fixed = current().experiments;
   const auto columns = table_columns( db, "experiments" );
   const std::string sql = upper( create_sql( db, "experiments" ).value_or( "" ) );
   const bool on_conflict = sql.find( "ON CONFLICT" ) != std::string::npos;
   bool in_order = columns.size() >= fixed.size() && sql.find( "AUTOINCREMENT" ) != std::string::npos;
   for( std::size_t i = 0; in_order && i < fixed.size(); ++i ) {
      in_order = iequals( columns[ i ].name, fixed[ i ].name ) && iequals( columns[ i ].type, fixed[ i ].type );
   }
   if( in_order && !on_conflict ) {
      return {};
   }
   std::vector< std::string > changes;
   // The legacy MoveIt reader stored neither memory limit nor seed: fill them as
   // the reference's --moveit mode stores them for the same logs.
   const bool moveit_legacy = !contains_column( columns, "memorylimit" ) && !contains_column( columns, "seed" );
   std::vector< column_info > properties;
   for( const auto& c : columns ) {
      if( !contains_column( fixed, c.name ) ) {
         properties.push_back( c );
      }
   }
   std::string names;
   std::string values;
   std::string added;
   for( const auto& f : fixed ) {
      names += ( names.empty() ? "" : ", " ) + quote( f.name );
      const auto old = std::find_if( columns.begin(), columns.end(), [ & ]( const column_info& c ) { return iequals( c.name, f.name ); } );
      std::string value;
      if( old != columns.end() ) {
         value = quote( old->name );
         if( !iequals( old->type, f.type ) ) {
            changes.push_back( "experiments." + f.name + ": " + ( old->type.empty() ? std::string( "no type" ) : old->type ) + " -> " + f.type );
         }
      }
      else {
         if( iequals( f.name, "version" ) ) {
            value = quote_literal( no_version );
         }
         else if( iequals( f.name, "runcount" ) ) {
            value = "-1";
         }
         else if( iequals( f.name, "memorylimit" ) && moveit_legacy ) {
            value = "0";
         }
         else if( iequals( f.name, "seed" ) && moveit_legacy ) {
            value = "'0'";
         }
         else {
            value = "NULL";
         }
         added += ( added.empty() ? "" : ", " ) + f.name + " = " + value;
      }
      values += ( values.empty() ? "" : ", " ) + value;
   }
   for( const auto& p : properties ) {
      names += ", " + quote( p.name );
      values += ", " + quote( p.name );
   }
   if( !added.empty() ) {
      changes.push_back( "experiments: added " + added );
   }
   if( on_conflict ) {
      changes.push_back( "experiments.id: ON CONFLICT REPLACE removed" );
   }
   if( changes.empty() ) {
      changes.push_back( "experiments: the 12 columns of the reference put first, in its order" );
   }

   // The documented rebuild (copy, drop, create, copy back), keeping the ids, the
   // AUTOINCREMENT counter, the indexes, triggers and views. The new table is
   // created by benchlog::sqlite from the reference's DDL, its properties added as
   // the reference adds them (ALTER TABLE ADD).
   const std::int64_t seq = sequence_of( db, "experiments" );
   const std::vector< schema_object > saved_views = drop_views( db );
   const std::vector< schema_object > dependents = triggers_and_indexes_of( db, "experiments" );
   exec( db, "CREATE TEMP TABLE benchlog_old_experiments AS SELECT * FROM main.experiments" );
   exec( db, "DROP TABLE main.experiments" );
   create_current_tables( db );
   for( const auto& p : properties ) {
      exec( db, "ALTER TABLE main.experiments ADD COLUMN " + quote( p.name ) + " " + benchlog::storage::safe_type( p.type ) );
   }
   exec( db, "INSERT INTO main.experiments (" + names + ") SELECT " + values + " FROM temp.benchlog_old_experiments ORDER BY " + quote( "id" ) );
   exec( db, "DROP TABLE temp.benchlog_old_experiments" );
   set_sequence_at_least( db, "experiments", seq );
   for( const auto& d : dependents ) {
      exec( db, d.sql );
   }
   restore_views( db, saved_views, false, ctx.notes );
   return changes;
}

// --- step 3 -----------------------------------------------------------------

std::vector< std::string > all_experiments( step_context& ctx )
{
   sqlite3* db = ctx.db;
   if( ctx.opts.keep_all_experiments || !has_table( db, "experiments" ) || !has_table( db, "runs" ) ) {
      return {};
   }
   std::vector< std::int64_t > ids;
   {
      statement s( db, "SELECT id FROM main.experiments WHERE name = ?1 ORDER BY id" );
      s.bind( 1, std::string_view( all_experiments_name ) );
      while( s.step() ) {
         ids.push_back( s.int64( 0 ) );
      }
   }
   if( ids.empty() ) {
      return {};
   }
   std::string id_list;
   for( const auto id : ids ) {
      id_list += ( id_list.empty() ? "" : ", " ) + std::to_string( id );
   }
   // A run of all_experiments is a copy when another experiment holds a run with
   // the same planner and values; MoveIt's script inserts it right after the
   // original (id - 1), so try that first and fall back to any run.
   std::string same;
   std::string values;
   for( const auto& c : table_columns( db, "runs" ) ) {
      if( iequals( c.name, "id" ) || iequals( c.name, "experimentid" ) ) {
         continue;
      }
      same += " AND b." + quote( c.name ) + " IS a." + quote( c.name );
      values += ( values.empty() ? "" : ", " ) + quote( c.name );
   }
   std::vector< std::string > changes;
   for( const auto id : ids ) {
      const std::string eid = std::to_string( id );
      const std::int64_t runs = query_int( db, "SELECT count(*) FROM main.runs WHERE experimentid = " + eid );
      std::int64_t without_twin = query_int( db, "SELECT count(*) FROM main.runs AS a WHERE a.experimentid = " + eid + " AND NOT EXISTS (SELECT 1 FROM main.runs AS b WHERE b.id = a.id - 1 AND b.experimentid NOT IN (" + id_list + ")" + same + ")" );
      if( without_twin > 0 ) {
         without_twin = query_int( db, "SELECT count(*) FROM (SELECT " + values + " FROM main.runs WHERE experimentid = " + eid + " EXCEPT SELECT " + values + " FROM main.runs WHERE experimentid NOT IN (" + id_list + "))" );
      }
      const std::int64_t progress = query_int( db, "SELECT count(*) FROM main.progress WHERE runid IN (SELECT id FROM main.runs WHERE experimentid = " + eid + ")" );
      if( without_twin > 0 || progress > 0 ) {
         ctx.notes.push_back( "experiment " + eid + " 'all_experiments' kept: " + ( without_twin > 0 ? plural( without_twin, "of its runs is", "of its runs are" ) + " not a copy of another experiment's run" : "progress rows refer to its runs" ) );
         continue;
      }
      exec( db, "DELETE FROM main.runs WHERE experimentid = " + eid );
      if( has_table( db, logs_table ) ) {
         exec( db, "DELETE FROM main." + quote( logs_table ) + " WHERE experimentid = " + eid );
      }
      exec( db, "DELETE FROM main.experiments WHERE id = " + eid );
      changes.push_back( "experiment " + eid + " 'all_experiments' removed with its " + plural( runs, "run", "runs" ) + ", copies of other experiments' runs" );
   }
   return changes;
}

// --- step 4 -----------------------------------------------------------------

// The value a text cell of a numeric column gets: what benchlog merge stores for
// the same text in a log (NULL for nan/inf/empty, 1/0 for true/false, a number
// for a comma decimal); the text itself when it is none of these.
enum class repair { none, null_value, boolean, comma_decimal };

repair classify( std::string_view text, value_kind kind, typed_value& v )
{
   v = interpret( text, kind );
   switch( v.t ) {
      case typed_value::tag::missing:
      case typed_value::tag::nan:
      case typed_value::tag::pos_inf:
      case typed_value::tag::neg_inf:
         return repair::null_value;
      case typed_value::tag::boolean:
         return v.nonstandard ? repair::boolean : repair::none;
      case typed_value::tag::real:
         return v.comma_decimal ? repair::comma_decimal : repair::none;
      default:
         return repair::none;
   }
}

bool text_argument( sqlite3_value* value, std::string_view& text )
{
   if( sqlite3_value_type( value ) != SQLITE_TEXT ) {
      return false;
   }
   const auto* p = reinterpret_cast< const char* >( sqlite3_value_text( value ) );
   text = std::string_view( p == nullptr ? "" : p, std::size_t( sqlite3_value_bytes( value ) ) );
   return true;
}

void repair_function( sqlite3_context* context, int, sqlite3_value** argv )
{
   std::string_view text;
   if( !text_argument( argv[ 0 ], text ) ) {
      sqlite3_result_value( context, argv[ 0 ] );
      return;
   }
   typed_value v;
   switch( classify( text, value_kind( sqlite3_value_int( argv[ 1 ] ) ), v ) ) {
      case repair::null_value:
         sqlite3_result_null( context );
         return;
      case repair::boolean:
         sqlite3_result_int( context, v.b ? 1 : 0 );
         return;
      case repair::comma_decimal:
         sqlite3_result_double( context, v.r );
         return;
      case repair::none:
         break;
   }
   sqlite3_result_value( context, argv[ 0 ] );
}

void repair_kind_function( sqlite3_context* context, int, sqlite3_value** argv )
{
   std::string_view text;
   typed_value v;
   if( !text_argument( argv[ 0 ], text ) ) {
      sqlite3_result_null( context );
      return;
   }
   switch( classify( text, value_kind( sqlite3_value_int( argv[ 1 ] ) ), v ) ) {
      case repair::null_value:
         sqlite3_result_text( context, "null", -1, SQLITE_STATIC );
         return;
      case repair::boolean:
         sqlite3_result_text( context, "boolean", -1, SQLITE_STATIC );
         return;
      case repair::comma_decimal:
         sqlite3_result_text( context, "comma", -1, SQLITE_STATIC );
         return;
      case repair::none:
         break;
   }
   sqlite3_result_text( context, "text", -1, SQLITE_STATIC );
}

bool is_numeric( value_kind k )
{
   return k == value_kind::boolean || k == value_kind::integer || k == value_kind::real || k == value_kind::enum_index;
}

std::vector< std::string > values( step_context& ctx )
{
   sqlite3* db = ctx.db;
   std::vector< std::string > changes;
   struct target {
      const char* table;
      std::size_t skip;   // leading id columns
   };
   if( !has_table( db, "experiments" ) ) {
      return {};
   }
   for( const target t : { target{ "experiments", 1 }, target{ "runs", 3 }, target{ "progress", 1 } } ) {
      const auto columns = table_columns( db, t.table );
      for( std::size_t i = t.skip; i < columns.size(); ++i ) {
         const auto& c = columns[ i ];
         const value_kind kind = kind_of_type( c.type );
         if( !is_numeric( kind ) ) {
            continue;
         }
         const std::string column = quote( c.name );
         const std::string k = std::to_string( int( kind ) );
         std::map< std::string, std::int64_t > found;
         {
            statement s( db, "SELECT benchlog_repair_kind(" + column + ", " + k + ") AS w, count(*) FROM main." + quote( t.table ) + " WHERE typeof(" + column + ") = 'text' GROUP BY w" );
            while( s.step() ) {
               found[ s.text( 0 ) ] = s.int64( 1 );
            }
         }
         if( found.empty() ) {
            continue;
         }
         const std::string where = std::string( t.table ) + "." + c.name + ": ";
         if( found.count( "text" ) != 0 ) {
            ctx.notes.push_back( where + plural( found[ "text" ], "text value", "text values" ) + " left as they are (not " + c.type + ")" );
         }
         if( found.size() == ( found.count( "text" ) != 0 ? 1u : 0u ) ) {
            continue;
         }
         exec( db, "UPDATE main." + quote( t.table ) + " SET " + column + " = benchlog_repair(" + column + ", " + k + ") WHERE typeof(" + column + ") = 'text' AND benchlog_repair_kind(" + column + ", " + k + ") <> 'text'" );
         if( found.count( "boolean" ) != 0 ) {
            changes.push_back( where + plural( found[ "boolean" ], "text boolean", "text booleans" ) + " (true/false) -> 1/0" );
         }
         if( found.count( "null" ) != 0 ) {
            changes.push_back( where + plural( found[ "null" ], "text value", "text values" ) + " (empty, nan, inf) -> NULL" );
         }
         if( found.count( "comma" ) != 0 ) {
            changes.push_back( where + plural( found[ "comma" ], "comma decimal", "comma decimals" ) + " -> numbers" );
         }
      }
   }
   // Planner Arena needs a version for every experiment.
   exec( db, "UPDATE main.experiments SET version = " + quote_literal( no_version ) + " WHERE version IS NULL" );
   if( const int n = sqlite3_changes( db ); n > 0 ) {
      changes.push_back( "experiments.version: " + plural( n, "NULL", "NULLs" ) + " -> '" + no_version + "'" );
   }
   return changes;
}

// --- step 5 -----------------------------------------------------------------

std::vector< std::string > benchlog_layout( step_context& ctx )
{
   sqlite3* db = ctx.db;
   const int version = user_version( db );
   const bool logs = has_table( db, logs_table );
   if( version >= current_version() && logs ) {
      return {};
   }
   std::vector< std::string > changes;
   create_current_tables( db );
   benchlog::sqlite::create_views( db );
   exec( db, "PRAGMA user_version = " + std::to_string( current_version() ) );
   if( !logs ) {
      changes.push_back( std::string( logs_table ) + " created (content hashes of merged logs)" );
   }
   changes.push_back( "views bestPlannerConfigsPerExperiment and bestPlannerConfigs recreated" );
   changes.push_back( "PRAGMA user_version " + std::to_string( version ) + " -> " + std::to_string( current_version() ) );
   if( detect( db ).kind != layout::benchlog ) {
      throw error( error::kind::unknown_layout, "the tables do not have the current layout after the migration" );
   }
   return changes;
}

}  // namespace

void register_functions( sqlite3* db )
{
   const int flags = SQLITE_UTF8 | SQLITE_DETERMINISTIC | SQLITE_DIRECTONLY;
   sqlite3_create_function( db, "benchlog_repair", 2, flags, nullptr, &repair_function, nullptr, nullptr );
   sqlite3_create_function( db, "benchlog_repair_kind", 2, flags, nullptr, &repair_kind_function, nullptr, nullptr );
}

const std::vector< step_definition >& step_definitions()
{
   static const std::vector< step_definition > all = {
      { { 1, "per-planner-tables", "the legacy MoveIt reader and OMPL's before 2014 kept one table per planner, which Planner Arena cannot read: their rows become runs (and progress), their configurations plannerConfigs" }, &per_planner_tables, true },
      { { 2, "experiment-columns", "Planner Arena takes the experiment parameters from column 13 on: experiments is rebuilt with the reference's 12 columns first, in its order and types (version 'OMPL 0.0.0' and cpuinfo NULL when missing, seed as text, no ON CONFLICT REPLACE)" }, &experiment_columns, true },
      { { 3, "all-experiments", "MoveIt's moveit_benchmark_statistics.py adds an all_experiments pseudo-experiment holding a copy of every run, which doubles every statistic over experiments: it is removed when each of its runs is a copy (kept with --keep-all-experiments)" }, &all_experiments, true },
      { { 4, "values", "numeric columns hold numbers or NULL only, as benchlog merge stores them: MoveIt 2's text true/false become 1/0 (else every success rate reads 0%), text nan/inf NULL, comma decimals numbers; a missing version becomes 'OMPL 0.0.0'" }, &values, false },
      { { 5, "benchlog-layout", "benchlog's own table of merged-log hashes, the reference's views computed from the current columns, and PRAGMA user_version" }, &benchlog_layout, false },
   };
   return all;
}

}  // namespace benchlog::migrate::detail
