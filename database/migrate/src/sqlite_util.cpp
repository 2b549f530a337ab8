#include "sqlite_util.hpp"

#include <sqlite3.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace benchlog::migrate::detail {

void rethrow( const std::string& prefix, const std::string& suffix )
{
   try {
      throw;
   }
   catch( const error& e ) {
      throw error( e.error_kind(), prefix + e.what() + suffix );
   }
   catch( const benchlog::sqlite::error& e ) {
      throw error( e.code() == SQLITE_NOTADB ? error::kind::not_a_database : error::kind::io, prefix + e.what() + suffix );
   }
   catch( const benchlog::storage::database_error& e ) {
      throw error( error::kind::io, prefix + e.what() + suffix );
   }
}

std::vector< schema_object > views( sqlite3* db )
{
   statement s( db, "SELECT name, sql FROM main.sqlite_master WHERE type = 'view' AND sql IS NOT NULL ORDER BY rowid" );
   std::vector< schema_object > out;
   while( s.step() ) {
      out.push_back( { s.text( 0 ), s.text( 1 ) } );
   }
   return out;
}

std::vector< schema_object > triggers_and_indexes_of( sqlite3* db, const std::string& table )
{
   statement s( db, "SELECT name, sql FROM main.sqlite_master WHERE type IN ('index', 'trigger') AND tbl_name = ?1 AND sql IS NOT NULL ORDER BY rowid" );
   s.bind( 1, table );
   std::vector< schema_object > out;
   while( s.step() ) {
      out.push_back( { s.text( 0 ), s.text( 1 ) } );
   }
   return out;
}

namespace {

// Checks the file before SQLite sees it, so that the errors are clear and a
// file that is not a database is never touched.
void check_file( const std::string& path, open_mode mode )
{
   struct stat st{};
   if( ::stat( path.c_str(), &st ) != 0 ) {
      if( mode == open_mode::create && errno == ENOENT ) {
         return;
      }
      throw error( error::kind::io, path + ": " + std::strerror( errno ) );
   }
   if( S_ISDIR( st.st_mode ) ) {
      throw error( error::kind::io, path + ": is a directory" );
   }
   if( st.st_size > 0 && !is_sqlite_file( path ) ) {
      std::ifstream in( path, std::ios::binary );
      if( !in ) {
         throw error( error::kind::io, path + ": cannot read the file" );
      }
      throw error( error::kind::not_a_database, path + ": not an SQLite database" );
   }
   if( mode != open_mode::read_only ) {
      // Root may write anything: honour the permission bits all the same.
      if( ( st.st_mode & ( S_IWUSR | S_IWGRP | S_IWOTH ) ) == 0 || ::access( path.c_str(), W_OK ) != 0 ) {
         throw error( error::kind::io, path + ": the file is read-only" );
      }
   }
}

}  // namespace

connection open_database( const std::string& path, open_mode mode, bool untrusted )
{
   check_file( path, mode );
   benchlog::sqlite::open_options o;
   o.read_only = mode == open_mode::read_only;
   o.create = mode == open_mode::create;
   o.untrusted = untrusted || o.read_only;
   o.foreign_keys = false;   // a table rebuilt by DROP and RENAME must not cascade
   try {
      connection db( path, o );
      // Reading the schema is what detects a damaged header.
      query_int( db.get(), "SELECT count(*) FROM main.sqlite_master" );
      if( mode != open_mode::read_only && sqlite3_db_readonly( db.get(), "main" ) == 1 ) {
         throw error( error::kind::io, path + ": the file is read-only" );
      }
      return db;
   }
   catch( const benchlog::sqlite::error& ) {
      rethrow( path + ": " );
   }
}

connection open_temporary()
{
   try {
      benchlog::sqlite::open_options o;
      o.foreign_keys = false;
      return benchlog::sqlite::open_temporary( o );
   }
   catch( const benchlog::sqlite::error& ) {
      rethrow( "temporary database: " );
   }
}

void copy_database( sqlite3* from, sqlite3* to, const std::string& context )
{
   guarded( context + ": ", [ & ] { benchlog::sqlite::copy_database( from, to, context ); } );
}

}  // namespace benchlog::migrate::detail
