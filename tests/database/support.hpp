// What the database suites share: running processes, reading a database table by
// table (values with their storage class), and comparing ours with the
// reference's while accounting for the deliberate fixes of spec/database.md.
#pragma once

#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "benchlog/storage.hpp"
#include "process.hpp"
#include "reference_cache.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace benchlog::test {

namespace fs = std::filesystem;

inline const char* reference_script() { return "/usr/bin/ompl_benchmark_statistics"; }
inline bool have_reference() { return fs::exists( reference_script() ); }

inline std::string read_file( const fs::path& p )
{
   std::ifstream f( p, std::ios::binary );
   std::stringstream s;
   s << f.rdbuf();
   return s.str();
}

inline void write_file( const fs::path& p, const std::string& text )
{
   std::ofstream( p, std::ios::binary ) << text;
}

inline process_result merge( const std::vector< std::string >& args )
{
   std::vector< std::string > argv = { benchlog_exe().string(), "merge" };
   argv.insert( argv.end(), args.begin(), args.end() );
   return run( argv );
}

// True when the reference would never return on the log: a "<<<|" block whose
// terminator never starts a line (it reads on at the end of the file forever).
inline bool reference_would_hang( const fs::path& log )
{
   std::istringstream in( read_file( log ) );
   std::string line;
   bool open = false;
   while( std::getline( in, line ) ) {
      if( !open && line.rfind( "<<<|", 0 ) == 0 ) {
         open = true;
      }
      else if( open && line.rfind( "|>>>", 0 ) == 0 ) {
         open = false;
      }
   }
   return open;
}

// ompl_benchmark_statistics -d DB [--moveit] LOG...; the status of the script
// (124 without running it when it would hang). Python without site packages (-S):
// the script needs none, and it starts several times faster. A new database's
// result comes from the reference_cache when it has it.
inline process_result reference( const fs::path& db, const std::vector< fs::path >& logs, bool moveit = false, bool append = false, bool mysql = false )
{
   if( !moveit ) {
      for( const auto& l : logs ) {
         if( reference_would_hang( l ) ) {
            process_result r;
            r.status = 124;
            return r;
         }
      }
   }
   // Generous: the corpus in one call takes the script tens of seconds on a busy machine.
   std::vector< std::string > argv = { "/usr/bin/timeout", "300", "/usr/bin/python3", "-S", reference_script(), "-d", db.string() };
   if( moveit ) {
      argv.push_back( "--moveit" );
   }
   if( append ) {
      argv.push_back( "-a" );
   }
   if( mysql ) {
      argv.push_back( "-m" );
   }
   for( const auto& l : logs ) {
      argv.push_back( l.string() );
   }
   if( append || mysql || fs::exists( db ) ) {
      return run( argv );   // depends on more than the logs: never kept
   }
   const reference_cache cache( reference_script(), { moveit ? "--moveit" : "" }, logs );
   if( const auto kept = cache.find( db ) ) {
      process_result r;
      r.status = kept->status;
      r.out = kept->out;
      r.err = kept->err;
      return r;
   }
   const process_result r = run( argv );
   cache.keep( r.status, r.out, r.err, db );
   return r;
}

// A value as SQLite stores it.
struct cell {
   int type = SQLITE_NULL;   // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB, SQLITE_NULL
   std::int64_t i = 0;
   double r = 0;
   std::string text;

   bool operator==( const cell& o ) const
   {
      if( type != o.type ) {
         return false;
      }
      switch( type ) {
         case SQLITE_INTEGER:
            return i == o.i;
         case SQLITE_FLOAT:
            return r == o.r || ( r != r && o.r != o.r );
         case SQLITE_NULL:
            return true;
         default:
            return text == o.text;
      }
   }
   std::string show() const
   {
      switch( type ) {
         case SQLITE_INTEGER:
            return "integer " + std::to_string( i );
         case SQLITE_FLOAT: {
            char b[ 40 ];
            std::snprintf( b, sizeof( b ), "real %.17g", r );
            return b;
         }
         case SQLITE_NULL:
            return "null";
         case SQLITE_TEXT:
            return "text '" + ( text.size() > 60 ? text.substr( 0, 60 ) + "..." : text ) + "'";
         default:
            return "blob";
      }
   }
};

struct column {
   std::string name;
   std::string type;
   int notnull = 0;
   std::string default_value;
   int pk = 0;
   bool operator==( const column& o ) const { return name == o.name && type == o.type && notnull == o.notnull && default_value == o.default_value && pk == o.pk; }
};

struct table {
   std::vector< column > columns;
   std::vector< std::vector< cell > > rows;   // in rowid order
};

class database {
public:
   explicit database( const fs::path& p )
   {
      if( sqlite3_open_v2( p.c_str(), &m_db, SQLITE_OPEN_READONLY, nullptr ) != SQLITE_OK ) {
         sqlite3_close( m_db );
         m_db = nullptr;
      }
   }
   ~database() { sqlite3_close( m_db ); }
   database( const database& ) = delete;
   database& operator=( const database& ) = delete;
   bool ok() const noexcept { return m_db != nullptr; }
   sqlite3* get() const noexcept { return m_db; }

   std::vector< std::vector< cell > > query( const std::string& sql ) const
   {
      std::vector< std::vector< cell > > out;
      sqlite3_stmt* s = nullptr;
      if( sqlite3_prepare_v2( m_db, sql.c_str(), -1, &s, nullptr ) != SQLITE_OK ) {
         return out;
      }
      while( sqlite3_step( s ) == SQLITE_ROW ) {
         std::vector< cell > row;
         for( int c = 0; c < sqlite3_column_count( s ); ++c ) {
            cell v;
            v.type = sqlite3_column_type( s, c );
            if( v.type == SQLITE_INTEGER ) {
               v.i = sqlite3_column_int64( s, c );
            }
            else if( v.type == SQLITE_FLOAT ) {
               v.r = sqlite3_column_double( s, c );
            }
            else if( v.type != SQLITE_NULL ) {
               const auto* t = reinterpret_cast< const char* >( sqlite3_column_text( s, c ) );
               v.text.assign( t, std::size_t( sqlite3_column_bytes( s, c ) ) );
            }
            row.push_back( std::move( v ) );
         }
         out.push_back( std::move( row ) );
      }
      sqlite3_finalize( s );
      return out;
   }

   std::optional< std::int64_t > scalar( const std::string& sql ) const
   {
      const auto rows = query( sql );
      if( rows.empty() || rows.front().empty() || rows.front().front().type != SQLITE_INTEGER ) {
         return std::nullopt;
      }
      return rows.front().front().i;
   }

   table read( const std::string& name ) const
   {
      table t;
      for( const auto& r : query( "PRAGMA table_info(" + storage::quote_identifier( name ) + ")" ) ) {
         t.columns.push_back( column{ r[ 1 ].text, r[ 2 ].text, int( r[ 3 ].i ), r[ 4 ].type == SQLITE_NULL ? std::string() : r[ 4 ].text, int( r[ 5 ].i ) } );
      }
      std::string select;
      for( const auto& c : t.columns ) {
         select += ( select.empty() ? "" : ", " ) + storage::quote_identifier( c.name );
      }
      if( !select.empty() ) {
         t.rows = query( "SELECT " + select + " FROM " + storage::quote_identifier( name ) + " ORDER BY rowid" );
      }
      return t;
   }

private:
   sqlite3* m_db = nullptr;
};

inline const std::vector< std::string >& reference_tables()
{
   static const std::vector< std::string > t = { "experiments", "plannerConfigs", "enums", "runs", "progress" };
   return t;
}

// Which deliberate fix explains a difference (spec/database.md, "Deliberate fixes").
enum class fix { none, whole_name, boolean_words, nonfinite, comma_decimal, safe_type, later_enum_values };

inline const char* to_string( fix f )
{
   switch( f ) {
      case fix::whole_name:
         return "whole name";
      case fix::boolean_words:
         return "true/false -> 1/0";
      case fix::nonfinite:
         return "non-finite -> NULL";
      case fix::comma_decimal:
         return "comma decimal -> number";
      case fix::safe_type:
         return "declared type from the whitelist";
      case fix::later_enum_values:
         return "enum values a later log adds";
      case fix::none:
         break;
   }
   return "none";
}

inline bool nonfinite_text( std::string t )
{
   if( !t.empty() && ( t[ 0 ] == '-' || t[ 0 ] == '+' ) ) {
      t.erase( 0, 1 );
   }
   std::transform( t.begin(), t.end(), t.begin(), []( unsigned char c ) { return char( std::tolower( c ) ); } );
   return t == "nan" || t == "inf" || t == "infinity";
}

inline bool whitelisted_type( const std::string& t )
{
   static const char* words[] = { "BOOLEAN", "INTEGER", "REAL", "ENUM", "DOUBLE", "STRING", "TEXT", "INT", "BIGINT" };
   std::string upper = t;
   std::transform( upper.begin(), upper.end(), upper.begin(), []( unsigned char c ) { return char( std::toupper( c ) ); } );
   for( const char* w : words ) {
      if( upper == w ) {
         return true;
      }
   }
   return upper.rfind( "VARCHAR(", 0 ) == 0 && upper.back() == ')';
}

inline std::string last_word( const std::string& s )
{
   std::istringstream in( s );
   std::string w;
   std::string last;
   while( in >> w ) {
      last = w;
   }
   return last;
}

// Why ours differs from the reference in this cell, or fix::none if unexplained.
inline fix explain( const std::string& table_name, const std::string& column_name, const cell& ours, const cell& ref )
{
   if( table_name == "experiments" && ( column_name == "name" || column_name == "hostname" || column_name == "setup" ) && ours.type == SQLITE_TEXT && ref.type == SQLITE_TEXT ) {
      if( ours.text.find_first_of( " \t" ) != std::string::npos && last_word( ours.text ) == ref.text ) {
         return fix::whole_name;
      }
   }
   if( ref.type == SQLITE_TEXT && ours.type == SQLITE_INTEGER && ( ( ref.text == "true" && ours.i == 1 ) || ( ref.text == "false" && ours.i == 0 ) ) ) {
      return fix::boolean_words;
   }
   if( ref.type == SQLITE_TEXT && ours.type == SQLITE_NULL && nonfinite_text( ref.text ) ) {
      return fix::nonfinite;
   }
   if( ref.type == SQLITE_TEXT && ( ours.type == SQLITE_FLOAT || ours.type == SQLITE_INTEGER ) && ref.text.find( ',' ) != std::string::npos ) {
      std::string dotted = ref.text;
      std::replace( dotted.begin(), dotted.end(), ',', '.' );
      const double expected = std::strtod( dotted.c_str(), nullptr );
      const double got = ours.type == SQLITE_FLOAT ? ours.r : double( ours.i );
      if( expected == got ) {
         return fix::comma_decimal;
      }
   }
   return fix::none;
}

struct comparison {
   std::vector< std::string > unexplained;      // differences no fix accounts for
   std::map< fix, std::size_t > fixes;          // differences a fix accounts for
   bool values_fixed() const
   {
      for( const auto& [ f, n ] : fixes ) {
         if( f != fix::whole_name && f != fix::safe_type && n > 0 ) {
            return true;
         }
      }
      return false;
   }
};

// Table by table, column by column (name, order, declared type, constraints),
// row by row, value by value with its storage class; then sqlite_sequence and views.
inline comparison compare( const fs::path& ours_path, const fs::path& ref_path )
{
   comparison out;
   const database ours( ours_path );
   const database ref( ref_path );
   if( !ours.ok() || !ref.ok() ) {
      out.unexplained.push_back( "cannot open a database" );
      return out;
   }
   for( const auto& name : reference_tables() ) {
      const table a = ours.read( name );
      const table b = ref.read( name );
      if( a.columns.size() != b.columns.size() ) {
         out.unexplained.push_back( name + ": " + std::to_string( a.columns.size() ) + " columns, the reference has " + std::to_string( b.columns.size() ) );
         continue;
      }
      bool columns_ok = true;
      for( std::size_t c = 0; c < a.columns.size(); ++c ) {
         if( a.columns[ c ] == b.columns[ c ] ) {
            continue;
         }
         column relaxed = a.columns[ c ];
         relaxed.type = b.columns[ c ].type;
         if( relaxed == b.columns[ c ] && !whitelisted_type( b.columns[ c ].type ) && a.columns[ c ].type == storage::safe_type( b.columns[ c ].type ) ) {
            ++out.fixes[ fix::safe_type ];
            continue;
         }
         columns_ok = false;
         out.unexplained.push_back( name + " column " + std::to_string( c ) + ": '" + a.columns[ c ].name + "' " + a.columns[ c ].type + ", the reference has '" + b.columns[ c ].name + "' " + b.columns[ c ].type );
      }
      if( !columns_ok ) {
         continue;
      }
      if( name == "enums" && a.rows.size() > b.rows.size() ) {
         // The reference keeps the values of the first log naming an enum; benchlog adds
         // the values later logs have beyond those (a row of ours the reference lacks, for
         // an enum name the reference has). Every reference row must be there unchanged.
         std::vector< std::vector< cell > > extra;
         for( const auto& row : a.rows ) {
            if( std::find( b.rows.begin(), b.rows.end(), row ) == b.rows.end() ) {
               extra.push_back( row );
            }
         }
         const bool all_kept = std::all_of( b.rows.begin(), b.rows.end(), [ & ]( const auto& row ) { return std::find( a.rows.begin(), a.rows.end(), row ) != a.rows.end(); } );
         const bool later = std::all_of( extra.begin(), extra.end(), [ & ]( const auto& row ) {
            return std::any_of( b.rows.begin(), b.rows.end(), [ & ]( const auto& r ) { return r[ 0 ] == row[ 0 ] && r[ 1 ].i < row[ 1 ].i; } ) &&
                   std::none_of( b.rows.begin(), b.rows.end(), [ & ]( const auto& r ) { return r[ 0 ] == row[ 0 ] && r[ 1 ] == row[ 1 ]; } );
         } );
         if( all_kept && later && extra.size() == a.rows.size() - b.rows.size() ) {
            out.fixes[ fix::later_enum_values ] += extra.size();
         }
         else {
            out.unexplained.push_back( "enums: rows the reference lacks that no fix explains" );
         }
         continue;
      }
      if( a.rows.size() != b.rows.size() ) {
         out.unexplained.push_back( name + ": " + std::to_string( a.rows.size() ) + " rows, the reference has " + std::to_string( b.rows.size() ) );
         continue;
      }
      for( std::size_t r = 0; r < a.rows.size(); ++r ) {
         for( std::size_t c = 0; c < a.columns.size(); ++c ) {
            const cell& x = a.rows[ r ][ c ];
            const cell& y = b.rows[ r ][ c ];
            if( x == y ) {
               continue;
            }
            const fix f = explain( name, a.columns[ c ].name, x, y );
            if( f != fix::none ) {
               ++out.fixes[ f ];
               continue;
            }
            if( out.unexplained.size() < 20 ) {
               out.unexplained.push_back( name + " row " + std::to_string( r + 1 ) + " column '" + a.columns[ c ].name + "': " + x.show() + ", the reference has " + y.show() );
            }
         }
      }
   }
   const auto sequence = "SELECT name, seq FROM sqlite_sequence WHERE name IN ('experiments', 'plannerConfigs', 'runs') ORDER BY name";
   if( !( ours.query( sequence ) == ref.query( sequence ) ) ) {
      out.unexplained.push_back( "sqlite_sequence differs" );
   }
   const auto views = "SELECT name, sql FROM sqlite_master WHERE type = 'view' ORDER BY name";
   if( !( ours.query( views ) == ref.query( views ) ) ) {
      out.unexplained.push_back( "the views are not the reference's" );
   }
   else if( !out.values_fixed() ) {
      for( const char* v : { "bestPlannerConfigsPerExperiment", "bestPlannerConfigs" } ) {
         const std::string q = std::string( "SELECT * FROM " ) + v;
         if( !( ours.query( q ) == ref.query( q ) ) ) {
            out.unexplained.push_back( std::string( "view " ) + v + " gives other rows" );
         }
      }
   }
   return out;
}

inline std::string describe( const comparison& c )
{
   std::string s;
   for( const auto& u : c.unexplained ) {
      s += "  " + u + "\n";
   }
   return s;
}

}  // namespace benchlog::test
