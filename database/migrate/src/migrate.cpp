// The migration runner: one transaction per step, recorded with the step.
#include <sqlite3.h>

#include "internal.hpp"

namespace benchlog::migrate {

using namespace detail;

const std::vector< step_description >& steps()
{
   static const std::vector< step_description > all = [] {
      std::vector< step_description > out;
      for( const auto& d : step_definitions() ) {
         out.push_back( d.description );
      }
      return out;
   }();
   return all;
}

namespace {

// PRAGMA foreign_keys is a no-op inside a transaction: it is switched off before
// the steps begin and restored after the last one ends (12-step procedure, 1 and 12).
class foreign_keys_off {
public:
   explicit foreign_keys_off( sqlite3* db )
      : m_db( db ),
        m_was_on( query_int( db, "PRAGMA foreign_keys" ) != 0 )
   {
      if( m_was_on ) {
         exec( db, "PRAGMA foreign_keys = OFF" );
      }
   }
   ~foreign_keys_off()
   {
      if( m_was_on ) {
         sqlite3_exec( m_db, "PRAGMA foreign_keys = ON", nullptr, nullptr, nullptr );
      }
   }
   foreign_keys_off( const foreign_keys_off& ) = delete;
   foreign_keys_off& operator=( const foreign_keys_off& ) = delete;

private:
   sqlite3* m_db;
   bool m_was_on;
};

std::int64_t foreign_key_violations( sqlite3* db )
{
   statement s( db, "PRAGMA main.foreign_key_check" );
   std::int64_t n = 0;
   while( s.step() ) {
      ++n;
   }
   return n;
}

void record( sqlite3* db, const step_description& step, const std::string& summary )
{
   exec( db, std::string( "CREATE TABLE IF NOT EXISTS main." ) + migrations_table + " (step INTEGER PRIMARY KEY, name TEXT NOT NULL, applied_at TEXT NOT NULL, summary TEXT)" );
   statement s( db, std::string( "INSERT OR REPLACE INTO main." ) + migrations_table + " (step, name, applied_at, summary) VALUES (?1, ?2, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'), ?3)" );
   s.bind( 1, std::int64_t( step.number ) ).bind( 2, std::string_view( step.name ) ).bind( 3, summary );
   s.step();
}

std::string join( const std::vector< std::string >& parts, const char* separator )
{
   std::string out;
   for( const auto& p : parts ) {
      out += ( out.empty() ? "" : separator ) + p;
   }
   return out;
}

void refuse( const detected_layout& d, const std::string& what )
{
   if( d.kind == layout::unknown ) {
      throw error( error::kind::unknown_layout, what + ": not a benchmark database layout that benchlog knows" + ( d.notes.empty() ? std::string() : " (" + join( d.notes, "; " ) + ")" ) );
   }
   if( d.kind == layout::benchlog_newer ) {
      throw error( error::kind::newer_layout, what + ": written by a newer benchlog (" + join( d.notes, "; " ) + ")" );
   }
}

void quick_check( sqlite3* db, const std::string& path )
{
   statement s( db, "PRAGMA quick_check(1)" );
   if( s.step() && s.text( 0 ) != "ok" ) {
      throw error( error::kind::io, path + ": the database is damaged: " + s.text( 0 ) );
   }
}

}  // namespace

report migrate( sqlite3* db, const options& opts )
try {
   report r;
   r.before = detect( db );
   refuse( r.before, "database" );
   if( r.before.kind == layout::benchlog ) {
      return r;
   }
   if( sqlite3_get_autocommit( db ) == 0 ) {
      throw error( error::kind::io, "cannot migrate inside an open transaction" );
   }
   register_functions( db );
   const foreign_keys_off guard( db );
   for( const auto& def : step_definitions() ) {
      const step_description& step = def.description;
      if( opts.before_step ) {
         opts.before_step( step.number );
      }
      try {
         transaction t( db );
         const std::int64_t violations_before = def.checks_foreign_keys ? foreign_key_violations( db ) : 0;
         step_context ctx{ db, opts, r.notes };
         std::vector< std::string > changes = def.apply( ctx );
         if( changes.empty() ) {
            continue;   // nothing to do: the transaction rolls back, nothing is recorded
         }
         if( def.checks_foreign_keys ) {
            if( const std::int64_t after = foreign_key_violations( db ); after > violations_before ) {
               throw error( error::kind::io, "PRAGMA foreign_key_check found " + std::to_string( after - violations_before ) + " new violations" );
            }
         }
         record( db, step, join( changes, "; " ) );
         if( opts.before_commit ) {
            opts.before_commit( step.number, db );
         }
         t.commit();
         r.steps.push_back( { step.number, step.name, std::move( changes ) } );
      }
      catch( ... ) {
         rethrow( "step " + std::to_string( step.number ) + " (" + step.name + ") failed and was rolled back: " );
      }
   }
   return r;
}
catch( ... ) {
   rethrow( "" );
}

report migrate_file( const std::string& path, const options& opts )
try {
   {
      // A database that needs nothing is only read, so that a read-only file
      // in the current layout is not an error.
      const connection ro = open_database( path, open_mode::read_only );
      const detected_layout d = detect( ro.get() );
      refuse( d, path );
      if( d.kind == layout::benchlog ) {
         report r;
         r.before = d;
         return r;
      }
   }
   const connection db = open_database( path, open_mode::read_write );
   if( opts.on_open ) {
      opts.on_open( db.get() );
   }
   quick_check( db.get(), path );
   try {
      return migrate( db.get(), opts );
   }
   catch( ... ) {
      rethrow( path + ": " );
   }
}
catch( ... ) {
   rethrow( "" );
}

report check_file( const std::string& path, const options& opts )
try {
   const connection source = open_database( path, open_mode::read_only );
   const detected_layout d = detect( source.get() );
   refuse( d, path );
   report r;
   r.before = d;
   if( d.kind == layout::benchlog ) {
      return r;
   }
   const connection copy = open_temporary();
   copy_database( source.get(), copy.get(), path );
   options plain;
   plain.keep_all_experiments = opts.keep_all_experiments;
   try {
      r = migrate( copy.get(), plain );
   }
   catch( ... ) {
      rethrow( path + ": " );
   }
   r.before = d;
   return r;
}
catch( ... ) {
   rethrow( "" );
}

std::vector< applied_migration > history( sqlite3* db )
try {
   std::vector< applied_migration > out;
   if( !has_table( db, migrations_table ) ) {
      return out;
   }
   statement s( db, std::string( "SELECT step, name, applied_at, summary FROM main." ) + migrations_table + " ORDER BY step" );
   while( s.step() ) {
      out.push_back( { int( s.int64( 0 ) ), s.text( 1 ), s.text( 2 ), s.text( 3 ) } );
   }
   return out;
}
catch( ... ) {
   rethrow( "" );
}

}  // namespace benchlog::migrate
