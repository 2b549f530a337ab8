// Helpers of the fault sweeps (vfs_faults_test.cpp in process, cli_faults_test.cpp
// through the CLI): scratch folders, database files with their journals, what a
// database holds (to compare "as before" and "whole"), the faults swept.
#pragma once

#include <gtest/gtest.h>

#include <sqlite3.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fault_vfs.hpp"
#include "test_env.hpp"

namespace benchlog::test {

namespace fs = std::filesystem;

inline std::string read_bytes( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

inline void write_bytes( const fs::path& p, const std::string& text )
{
   std::ofstream( p, std::ios::binary | std::ios::trunc ) << text;
}

// The database and whatever SQLite keeps beside it.
inline const char* const side_files[] = { "", "-journal", "-wal", "-shm" };

inline void remove_database( const fs::path& db )
{
   for( const char* suffix : side_files ) {
      std::error_code ec;
      fs::remove( db.string() + suffix, ec );
   }
}

inline void copy_database( const fs::path& from, const fs::path& to )
{
   remove_database( to );
   for( const char* suffix : side_files ) {
      if( fs::exists( from.string() + suffix ) ) {
         fs::copy_file( from.string() + suffix, to.string() + suffix );
      }
   }
}

// What "exactly as before" compares: integrity, the schema, and every row of every
// table (the merge and migration timestamps left out), read through the real VFS
// (the shim's counts stay those of the code under test). Opened read-write: the next
// connection rolls a hot journal back or recovers the WAL, as any reader would.
struct state {
   bool exists = false;
   std::string integrity;
   std::string schema;                          // tables, indexes, user_version
   std::string views;                           // the reference's two views
   std::map< std::string, std::string > rows;   // table -> its rows as text
   std::map< std::string, long long > counts;   // table -> rows (for messages)
   bool same_data( const state& o ) const { return exists == o.exists && schema == o.schema && rows == o.rows; }
   bool operator==( const state& o ) const { return same_data( o ) && views == o.views; }
};

inline state read_state( const fs::path& db )
{
   state s;
   s.exists = fs::exists( db );
   if( !s.exists ) {
      return s;
   }
   sqlite3* c = nullptr;
   if( sqlite3_open_v2( db.c_str(), &c, SQLITE_OPEN_READWRITE, "unix" ) != SQLITE_OK ) {
      s.integrity = std::string( "cannot open: " ) + sqlite3_errmsg( c );
      sqlite3_close( c );
      return s;
   }
   auto each = [ & ]( const std::string& sql, const std::function< void( sqlite3_stmt* ) >& f ) {
      sqlite3_stmt* st = nullptr;
      if( sqlite3_prepare_v2( c, sql.c_str(), -1, &st, nullptr ) != SQLITE_OK ) {
         s.integrity += " [" + sql + ": " + sqlite3_errmsg( c ) + "]";
         return;
      }
      while( sqlite3_step( st ) == SQLITE_ROW ) {
         f( st );
      }
      sqlite3_finalize( st );
   };
   auto text = []( sqlite3_stmt* st, int i ) {
      const auto* t = sqlite3_column_text( st, i );
      return t == nullptr ? std::string( "NULL" ) : std::string( reinterpret_cast< const char* >( t ) );
   };
   each( "PRAGMA integrity_check", [ & ]( sqlite3_stmt* st ) { s.integrity += text( st, 0 ); } );
   std::vector< std::string > tables;
   each( "SELECT type, name, sql FROM sqlite_master ORDER BY type, name", [ & ]( sqlite3_stmt* st ) {
      ( text( st, 0 ) == "view" ? s.views : s.schema ) += text( st, 0 ) + " " + text( st, 1 ) + ": " + text( st, 2 ) + "\n";
      if( text( st, 0 ) == "table" ) {
         tables.push_back( text( st, 1 ) );
      }
   } );
   each( "PRAGMA user_version", [ & ]( sqlite3_stmt* st ) { s.schema += "user_version " + text( st, 0 ) + "\n"; } );
   for( const auto& t : tables ) {
      std::string& rows = s.rows[ t ];
      each( "SELECT * FROM \"" + t + "\"", [ & ]( sqlite3_stmt* st ) {
         for( int i = 0; i < sqlite3_column_count( st ); ++i ) {
            const std::string column = sqlite3_column_name( st, i );
            rows += column == "merged_at" || column == "applied_at" ? std::string( "-" ) : text( st, i );
            rows += '|';
         }
         rows += '\n';
         ++s.counts[ t ];
      } );
   }
   sqlite3_close( c );
   return s;
}

// The first line where two states differ, for failure messages.
inline std::string first_difference( const state& a, const state& b )
{
   auto first_line = []( const std::string& x, const std::string& y ) {
      const auto at = std::size_t( std::mismatch( x.begin(), x.end(), y.begin(), y.end() ).first - x.begin() );
      const std::size_t from = x.rfind( '\n', at == 0 ? 0 : at - 1 );
      const std::size_t start = from == std::string::npos ? 0 : from + 1;
      return "'" + x.substr( start, 160 ) + "' vs '" + y.substr( start, 160 ) + "'";
   };
   if( a.schema != b.schema ) {
      return "schema: " + first_line( a.schema, b.schema );
   }
   if( a.views != b.views ) {
      return "views: " + first_line( a.views, b.views );
   }
   for( const auto& [ table, rows ] : a.rows ) {
      const auto other = b.rows.find( table );
      if( other == b.rows.end() ) {
         return "table " + table + " missing";
      }
      if( rows != other->second ) {
         return "table " + table + ": " + first_line( rows, other->second );
      }
   }
   return a.rows.size() != b.rows.size() ? "a table more" : "none";
}

inline std::string describe( const state& s )
{
   std::string out = s.exists ? "integrity " + s.integrity + ";" : "no file";
   for( const auto& [ table, n ] : s.counts ) {
      out += " " + table + ":" + std::to_string( n );
   }
   return out;
}

struct fault_kind {
   const char* name;
   fault_op op;
   int code;
   bool sticky;
};

// The faults swept: a dead or full disk (sticky), a one-off error (transient).
inline const fault_kind fault_kinds[] = {
   { "write EIO, sticky", fault_op::write, SQLITE_IOERR_WRITE, true },
   { "write EIO, once", fault_op::write, SQLITE_IOERR_WRITE, false },
   { "write torn + SQLITE_FULL, sticky", fault_op::write, SQLITE_FULL, true },
   { "fsync EIO, sticky", fault_op::sync, SQLITE_IOERR_FSYNC, true },
   { "fsync EIO, once", fault_op::sync, SQLITE_IOERR_FSYNC, false },
   { "truncate EIO, sticky", fault_op::truncate, SQLITE_IOERR_TRUNCATE, true },
   { "read EIO, sticky", fault_op::read, SQLITE_IOERR_READ, true },
   { "read EIO, once", fault_op::read, SQLITE_IOERR_READ, false },
   { "short read (zero-filled), once", fault_op::read, SQLITE_IOERR_SHORT_READ, false },
   { "delete EIO, sticky", fault_op::remove, SQLITE_IOERR_DELETE, true },
   { "delete EIO, once", fault_op::remove, SQLITE_IOERR_DELETE, false },
};

// The fault points: every k up to n + 1 (one past the last call: no fault), or
// `limit` points spread evenly over them. Under the sanitizers, where each point
// costs several times as long, half as many: the normal pass sweeps the full set.
inline std::vector< std::uint64_t > fault_points( std::uint64_t n, std::uint64_t limit )
{
   if( under_address_sanitizer ) {
      limit = std::max< std::uint64_t >( 2, limit / 2 );
   }
   std::vector< std::uint64_t > out;
   const std::uint64_t step = n + 1 <= limit ? 1 : ( n + limit ) / limit;
   for( std::uint64_t k = 1; k <= n + 1; k += step ) {
      out.push_back( k );
   }
   if( out.back() != n + 1 ) {
      out.push_back( n + 1 );
   }
   return out;
}

}  // namespace benchlog::test
