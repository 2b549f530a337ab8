// Log -> database through the storage writer into an in-memory SQLite database,
// on arbitrary bytes. Properties: merge_logs never throws, the database passes
// PRAGMA integrity_check, and a rejected log leaves no row behind.
#include <sqlite3.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"

namespace {

long long count( sqlite3* db, const char* sql )
{
   sqlite3_stmt* st = nullptr;
   if( sqlite3_prepare_v2( db, sql, -1, &st, nullptr ) != SQLITE_OK ) {
      std::abort();
   }
   long long n = -1;
   if( sqlite3_step( st ) == SQLITE_ROW ) {
      n = sqlite3_column_int64( st, 0 );
   }
   sqlite3_finalize( st );
   return n;
}

std::string integrity( sqlite3* db )
{
   sqlite3_stmt* st = nullptr;
   sqlite3_prepare_v2( db, "PRAGMA integrity_check", -1, &st, nullptr );
   std::string out;
   while( sqlite3_step( st ) == SQLITE_ROW ) {
      out += reinterpret_cast< const char* >( sqlite3_column_text( st, 0 ) );
   }
   sqlite3_finalize( st );
   return out;
}

// merge_logs reads files: the input goes to one file per process, rewritten each time.
const std::string& input_path()
{
   static const std::string path = [] {
      const char* tmp = std::getenv( "TMPDIR" );
      return std::string( tmp != nullptr && *tmp != '\0' ? tmp : "/tmp" ) + "/benchlog-sqlite-fuzz-" + std::to_string( ::getpid() ) + ".log";
   }();
   return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput( const std::uint8_t* data, std::size_t size )
{
   const std::string& path = input_path();
   if( std::FILE* f = std::fopen( path.c_str(), "wb" ) ) {
      std::fwrite( data, 1, size, f );
      std::fclose( f );
   }
   else {
      std::abort();
   }
   benchlog::sqlite::connection c( ":memory:" );
   benchlog::sqlite::backend db( c );
   // As `benchlog merge` does: the layout first, so that a rejected log is checked
   // against existing (empty) tables.
   db.begin();
   db.ensure_schema();
   db.commit();
   benchlog::storage::merge_options options;
   options.jobs = 1;
   const benchlog::storage::merge_summary summary = benchlog::storage::merge_logs( db, { path }, options );
   std::remove( path.c_str() );
   if( summary.database_failed || summary.logs.size() != 1 ) {
      std::abort();   // an in-memory database does not fail: a failure is the writer's bug
   }
   if( integrity( c.get() ) != "ok" ) {
      std::abort();
   }
   const auto& r = summary.logs.front();
   const long long logs = count( c.get(), "SELECT count(*) FROM benchlog_logs" );
   const long long experiments = count( c.get(), "SELECT count(*) FROM experiments" );
   const long long runs = count( c.get(), "SELECT count(*) FROM runs" );
   if( r.outcome == benchlog::storage::log_outcome::merged ) {
      if( logs != 1 || experiments != 1 || runs != static_cast< long long >( r.runs ) ) {
         std::abort();
      }
   }
   else if( logs > 0 || experiments > 0 || runs > 0 ) {
      std::abort();   // a rejected log left a trace
   }
   return 0;
}
