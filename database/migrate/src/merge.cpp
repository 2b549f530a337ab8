// Merging whole databases: the source is copied to a temporary file, migrated
// there, attached to the target's connection and copied in one transaction with
// its ids remapped.
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "internal.hpp"

namespace benchlog::migrate {

using namespace detail;

namespace {

constexpr const char* source_schema = "benchlog_source";

// A file of our own in the temporary folder, removed (with its journal) at the end.
class temporary_file {
public:
   temporary_file()
   {
      std::error_code ec;
      std::string pattern = ( std::filesystem::temp_directory_path( ec ) / "benchlog-merge-XXXXXX" ).string();
      const int fd = ::mkstemp( pattern.data() );
      if( fd < 0 ) {
         throw error( error::kind::io, "cannot create a temporary file in " + std::filesystem::temp_directory_path( ec ).string() );
      }
      ::close( fd );
      m_path = pattern;
   }
   ~temporary_file()
   {
      std::error_code ec;
      std::filesystem::remove( m_path, ec );
      std::filesystem::remove( m_path + "-journal", ec );
   }
   temporary_file( const temporary_file& ) = delete;
   temporary_file& operator=( const temporary_file& ) = delete;
   const std::string& path() const noexcept { return m_path; }

private:
   std::string m_path;
};

// DETACH runs after the transaction has ended (it is declared before it).
class attached {
public:
   attached( sqlite3* db, const std::string& path )
      : m_db( db )
   {
      statement s( db, std::string( "ATTACH DATABASE ?1 AS " ) + source_schema );
      s.bind( 1, path );
      s.step();
   }
   ~attached()
   {
      sqlite3_exec( m_db, ( std::string( "DETACH DATABASE " ) + source_schema ).c_str(), nullptr, nullptr, nullptr );
   }
   attached( const attached& ) = delete;
   attached& operator=( const attached& ) = delete;

private:
   sqlite3* m_db;
};

std::string src( const char* table )
{
   return std::string( source_schema ) + "." + quote( table );
}

// Adds to main.<table> the columns of the source's table that it lacks, with a
// whitelisted declared type. Returns the source's columns.
std::vector< column_info > add_columns( sqlite3* db, const char* table, merge_report& out )
{
   const auto source = table_columns( db, table, source_schema );
   auto target = table_columns( db, table, "main" );
   for( const auto& c : source ) {
      if( contains_column( target, c.name ) ) {
         continue;
      }
      const std::string type = benchlog::storage::safe_type( c.type );
      exec( db, "ALTER TABLE main." + quote( table ) + " ADD COLUMN " + quote( c.name ) + ( type.empty() ? "" : " " + type ) );
      target.push_back( { c.name, type } );
      out.columns_added.push_back( std::string( table ) + "." + quote( c.name ) + ( type.empty() ? "" : " " + type ) );
   }
   return source;
}

void merge_rows( sqlite3* db, const merge_options& opts, merge_report& out )
{
   const auto experiment_columns = add_columns( db, "experiments", out );
   const auto run_columns = add_columns( db, "runs", out );
   const auto progress_columns = add_columns( db, "progress", out );
   const auto& fixed = current().experiments;

   // Experiments: a source experiment whose 11 fixed values (all but id) equal
   // those of a target experiment is the same log merged before.
   exec( db, "CREATE TEMP TABLE benchlog_merge_experiments (old INTEGER PRIMARY KEY, new INTEGER NOT NULL, copied INTEGER NOT NULL)" );
   {
      std::string select = "SELECT id";
      std::string names;
      std::string params;
      int n = 0;
      for( const auto& c : experiment_columns ) {
         if( iequals( c.name, "id" ) ) {
            continue;
         }
         select += ", " + quote( c.name );
         names += ( names.empty() ? "" : ", " ) + quote( c.name );
         params += ( params.empty() ? "?" : ", ?" ) + std::to_string( ++n );
      }
      std::string same;
      std::vector< int > same_index;   // column of the select for each parameter of `same`
      for( std::size_t f = 1; f < fixed.size(); ++f ) {
         for( std::size_t i = 0; i < experiment_columns.size(); ++i ) {
            if( iequals( experiment_columns[ i ].name, fixed[ f ].name ) ) {
               same_index.push_back( int( i ) );
               same += std::string( same.empty() ? "" : " AND " ) + quote( fixed[ f ].name ) + " IS ?" + std::to_string( same_index.size() );
            }
         }
      }
      statement rows( db, select + " FROM " + src( "experiments" ) + " ORDER BY id" );
      // Only experiments that were there before: two equal experiments of the source are both copied.
      const std::int64_t last_before = query_int( db, "SELECT coalesce(max(id), 0) FROM main.experiments" );
      statement find( db, "SELECT id FROM main.experiments WHERE " + same + " AND id <= " + std::to_string( last_before ) + " ORDER BY id LIMIT 1" );
      statement insert( db, "INSERT INTO main.experiments (" + names + ") VALUES (" + params + ")" );
      statement map( db, "INSERT INTO temp.benchlog_merge_experiments (old, new, copied) VALUES (?1, ?2, ?3)" );
      // Position in `rows` of experiment_columns[i]: id is 0, the others follow in order.
      std::vector< int > position( experiment_columns.size(), 0 );
      for( int i = 0, p = 1; i < int( experiment_columns.size() ); ++i ) {
         position[ std::size_t( i ) ] = iequals( experiment_columns[ std::size_t( i ) ].name, "id" ) ? 0 : p++;
      }
      while( rows.step() ) {
         const std::int64_t old_id = rows.int64( 0 );
         if( !opts.allow_duplicates ) {
            find.reset();
            for( std::size_t k = 0; k < same_index.size(); ++k ) {
               find.bind_value( int( k + 1 ), rows.value( position[ std::size_t( same_index[ k ] ) ] ) );
            }
            if( find.step() ) {
               map.reset();
               map.bind( 1, old_id ).bind( 2, find.int64( 0 ) ).bind( 3, std::int64_t( 0 ) );
               map.step();
               ++out.duplicate_experiments;
               continue;
            }
         }
         insert.reset();
         for( int k = 1; k <= n; ++k ) {
            insert.bind_value( k, rows.value( k ) );
         }
         insert.step();
         map.reset();
         map.bind( 1, old_id ).bind( 2, std::int64_t( sqlite3_last_insert_rowid( db ) ) ).bind( 3, std::int64_t( 1 ) );
         map.step();
         ++out.experiments;
      }
   }

   // Planner configurations are shared by (name, settings), as the reference shares them.
   exec( db, "CREATE TEMP TABLE benchlog_merge_planners (old INTEGER PRIMARY KEY, new INTEGER NOT NULL)" );
   {
      statement rows( db, "SELECT id, name, settings FROM " + src( "plannerConfigs" ) + " AS p WHERE id IN (SELECT r.plannerid FROM " + src( "runs" ) + " AS r JOIN temp.benchlog_merge_experiments AS e ON e.old = r.experimentid AND e.copied = 1) OR NOT EXISTS (SELECT 1 FROM " + src( "runs" ) + " AS r WHERE r.plannerid = p.id) ORDER BY id" );
      statement find( db, "SELECT id FROM main.plannerConfigs WHERE name = ?1 AND settings IS ?2 ORDER BY id LIMIT 1" );
      statement insert( db, "INSERT INTO main.plannerConfigs (name, settings) VALUES (?1, ?2)" );
      statement map( db, "INSERT INTO temp.benchlog_merge_planners (old, new) VALUES (?1, ?2)" );
      while( rows.step() ) {
         find.reset();
         find.bind_value( 1, rows.value( 1 ) ).bind_value( 2, rows.value( 2 ) );
         std::int64_t id = 0;
         if( find.step() ) {
            id = find.int64( 0 );
            ++out.planners_shared;
         }
         else {
            insert.reset();
            insert.bind_value( 1, rows.value( 1 ) ).bind_value( 2, rows.value( 2 ) );
            insert.step();
            id = sqlite3_last_insert_rowid( db );
            ++out.planners_added;
         }
         map.reset();
         map.bind( 1, rows.int64( 0 ) ).bind( 2, id );
         map.step();
      }
   }

   // Enums: the target's description wins where both have a value.
   if( const std::int64_t differ = query_int( db, "SELECT count(*) FROM " + src( "enums" ) + " AS s JOIN main.enums AS m ON m.name = s.name AND m.value = s.value WHERE m.description IS NOT s.description" ); differ > 0 ) {
      out.notes.push_back( std::to_string( differ ) + " enum values have another description in the target: the target's kept" );
   }
   exec( db, "INSERT OR IGNORE INTO main.enums (name, value, description) SELECT name, value, description FROM " + src( "enums" ) + " ORDER BY name, value" );
   out.enums_added = std::size_t( sqlite3_changes( db ) );

   // Runs get new ids after the target's largest (or its AUTOINCREMENT counter).
   const std::int64_t base = std::max( query_int( db, "SELECT coalesce(max(id), 0) FROM main.runs" ), sequence_of( db, "runs" ) );
   exec( db, "CREATE TEMP TABLE benchlog_merge_runs (old INTEGER PRIMARY KEY, new INTEGER NOT NULL)" );
   {
      statement s( db, "INSERT INTO temp.benchlog_merge_runs (old, new) SELECT r.id, ?1 + row_number() OVER (ORDER BY r.id) FROM " + src( "runs" ) + " AS r JOIN temp.benchlog_merge_experiments AS e ON e.old = r.experimentid AND e.copied = 1" );
      s.bind( 1, base );
      s.step();
   }
   if( const std::int64_t orphans = query_int( db, "SELECT count(*) FROM " + src( "runs" ) + " WHERE experimentid IS NULL OR experimentid NOT IN (SELECT id FROM " + src( "experiments" ) + ")" ); orphans > 0 ) {
      out.notes.push_back( std::to_string( orphans ) + " runs of the source belong to no experiment: not merged" );
   }
   {
      std::string names = "id, experimentid, plannerid";
      std::string values = "m.new, e.new, p.new";
      for( std::size_t i = 3; i < run_columns.size(); ++i ) {
         names += ", " + quote( run_columns[ i ].name );
         values += ", r." + quote( run_columns[ i ].name );
      }
      exec( db, "INSERT INTO main.runs (" + names + ") SELECT " + values + " FROM " + src( "runs" ) + " AS r JOIN temp.benchlog_merge_runs AS m ON m.old = r.id JOIN temp.benchlog_merge_experiments AS e ON e.old = r.experimentid LEFT JOIN temp.benchlog_merge_planners AS p ON p.old = r.plannerid ORDER BY r.id" );
      out.runs = std::size_t( sqlite3_changes( db ) );
   }
   {
      std::string names = "runid";
      std::string values = "m.new";
      for( std::size_t i = 1; i < progress_columns.size(); ++i ) {
         names += ", " + quote( progress_columns[ i ].name );
         values += ", p." + quote( progress_columns[ i ].name );
      }
      exec( db, "INSERT OR IGNORE INTO main.progress (" + names + ") SELECT " + values + " FROM " + src( "progress" ) + " AS p JOIN temp.benchlog_merge_runs AS m ON m.old = p.runid ORDER BY p.rowid" );
      out.progress = std::size_t( sqlite3_changes( db ) );
   }

   // The source's merged-log hashes, so that merging one of its logs into the
   // target later is recognised as a duplicate.
   if( has_table( db, logs_table, source_schema ) && has_table( db, logs_table, "main" ) ) {
      const auto columns = table_columns( db, logs_table, source_schema );
      if( contains_column( columns, "hash" ) && contains_column( columns, "file" ) && contains_column( columns, "merged_at" ) && contains_column( columns, "experimentid" ) ) {
         exec( db, std::string( "INSERT OR IGNORE INTO main." ) + logs_table + " (hash, file, merged_at, experimentid) SELECT l.hash, l.file, l.merged_at, e.new FROM " + src( logs_table ) + " AS l JOIN temp.benchlog_merge_experiments AS e ON e.old = l.experimentid ORDER BY l.rowid" );
      }
   }

   exec( db, "DROP TABLE temp.benchlog_merge_experiments" );
   exec( db, "DROP TABLE temp.benchlog_merge_planners" );
   exec( db, "DROP TABLE temp.benchlog_merge_runs" );
}

}  // namespace

merge_report merge_database( sqlite3* target, const std::string& source_path, const merge_options& opts )
try {
   merge_report out;
   out.source = source_path;
   const detected_layout t = detect( target );
   if( t.kind != layout::benchlog && t.kind != layout::empty ) {
      throw error( error::kind::unknown_layout, std::string( "the target database has the layout " ) + to_string( t.kind ) + ", not the current one: run benchlog migrate on it first" );
   }

   // The source is only read: its copy is migrated to the current layout.
   const temporary_file copy;
   try {
      const connection source = open_database( source_path, open_mode::read_only );
      const detected_layout d = detect( source.get() );
      if( d.kind == layout::unknown || d.kind == layout::benchlog_newer ) {
         options none;
         migrate( source.get(), none );   // throws the detailed error
      }
      const connection scratch = open_database( copy.path(), open_mode::read_write, true );
      copy_database( source.get(), scratch.get(), source_path );
      options o;
      o.keep_all_experiments = opts.keep_all_experiments;
      out.migration = migrate( scratch.get(), o );
      out.migration.before = d;
   }
   catch( ... ) {
      rethrow( source_path + ": " );
   }

   try {
      const attached guard( target, copy.path() );
      transaction tr( target );
      if( t.kind == layout::empty ) {
         benchlog::sqlite::create_schema( target );
      }
      merge_rows( target, opts, out );
      // Merging a database again adds nothing and writes nothing.
      if( t.kind == layout::empty || out.experiments > 0 || out.planners_added > 0 || out.enums_added > 0 || !out.columns_added.empty() ) {
         benchlog::sqlite::create_views( target );
         tr.commit();
      }
   }
   catch( ... ) {
      rethrow( "merging " + source_path + ": ", " (nothing of it was merged)" );
   }
   return out;
}
catch( ... ) {
   rethrow( "" );
}

merge_report merge_database_file( const std::string& target_path, const std::string& source_path, const merge_options& opts )
{
   std::error_code ec;
   const bool existed = std::filesystem::exists( target_path, ec );
   try {
      const connection db = open_database( target_path, existed ? open_mode::read_write : open_mode::create );
      report target_migration;
      if( existed ) {
         const detected_layout t = detect( db.get() );
         if( t.kind != layout::benchlog && t.kind != layout::empty ) {
            options o;
            o.keep_all_experiments = opts.keep_all_experiments;
            try {
               target_migration = migrate( db.get(), o );
            }
            catch( ... ) {
               rethrow( target_path + ": " );
            }
         }
      }
      merge_report out = merge_database( db.get(), source_path, opts );
      for( const auto& s : target_migration.steps ) {
         out.notes.push_back( "target " + target_path + " migrated first: step " + std::to_string( s.number ) + " (" + s.name + ")" );
      }
      return out;
   }
   catch( ... ) {
      if( !existed ) {
         std::filesystem::remove( target_path, ec );
         std::filesystem::remove( target_path + "-journal", ec );
      }
      throw;
   }
}

}  // namespace benchlog::migrate
