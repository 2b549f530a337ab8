// Helpers of the report tests: databases built with SQL or with the reference
// script, reports as strings, the HTML checker, and SQL statistics.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "benchlog/report.hpp"
#include "process.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace benchlog::report::test {

namespace fs = std::filesystem;

inline const fs::path reference_script = "/usr/bin/ompl_benchmark_statistics";

using benchlog::test::temp_dir;
using benchlog::test::run;
using benchlog::test::run_shell;
using benchlog::test::shell_quote;

// Builds a database from logs with Debian's ompl_benchmark_statistics; false if unavailable.
inline bool reference_database( const std::vector< fs::path >& logs, const fs::path& db )
{
   if( !fs::exists( reference_script ) ) {
      return false;
   }
   std::vector< std::string > argv = { reference_script.string(), "-d", db.string() };
   for( const auto& log : logs ) {
      if( !fs::exists( log ) ) {
         return false;
      }
      argv.push_back( log.string() );
   }
   return run( argv ).status == 0 && fs::exists( db );
}

class connection {
public:
   explicit connection( const fs::path& path, bool read_only = false )
   {
      const int flags = read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      if( sqlite3_open_v2( path.c_str(), &m_db, flags, nullptr ) != SQLITE_OK ) {
         ADD_FAILURE() << "cannot open " << path << ": " << sqlite3_errmsg( m_db );
      }
   }
   ~connection() { sqlite3_close( m_db ); }
   connection( const connection& ) = delete;
   connection& operator=( const connection& ) = delete;

   void exec( const std::string& sql )
   {
      char* error = nullptr;
      if( sqlite3_exec( m_db, sql.c_str(), nullptr, nullptr, &error ) != SQLITE_OK ) {
         ADD_FAILURE() << "SQL failed: " << ( error != nullptr ? error : "?" ) << "\n" << sql.substr( 0, 300 );
         sqlite3_free( error );
      }
   }

   // Rows of text cells (NULL = nullopt), with ? parameters bound as text.
   std::vector< std::vector< std::optional< std::string > > > query( const std::string& sql, const std::vector< std::string >& parameters = {} )
   {
      std::vector< std::vector< std::optional< std::string > > > rows;
      sqlite3_stmt* stmt = nullptr;
      if( sqlite3_prepare_v2( m_db, sql.c_str(), -1, &stmt, nullptr ) != SQLITE_OK ) {
         ADD_FAILURE() << "SQL failed: " << sqlite3_errmsg( m_db ) << "\n" << sql;
         return rows;
      }
      for( std::size_t i = 0; i < parameters.size(); ++i ) {
         sqlite3_bind_text( stmt, static_cast< int >( i + 1 ), parameters[ i ].c_str(), -1, SQLITE_TRANSIENT );
      }
      while( sqlite3_step( stmt ) == SQLITE_ROW ) {
         std::vector< std::optional< std::string > > row;
         for( int c = 0; c < sqlite3_column_count( stmt ); ++c ) {
            if( sqlite3_column_type( stmt, c ) == SQLITE_NULL ) {
               row.emplace_back();
            }
            else {
               row.emplace_back( reinterpret_cast< const char* >( sqlite3_column_text( stmt, c ) ) );
            }
         }
         rows.push_back( std::move( row ) );
      }
      sqlite3_finalize( stmt );
      return rows;
   }

   std::optional< std::string > scalar( const std::string& sql, const std::vector< std::string >& parameters = {} )
   {
      const auto rows = query( sql, parameters );
      return rows.empty() || rows[ 0 ].empty() ? std::nullopt : rows[ 0 ][ 0 ];
   }

private:
   sqlite3* m_db = nullptr;
};

// The schema ompl_benchmark_statistics creates (dialects.md §3.3), for databases built in tests.
inline const char* const reference_schema = R"sql(
CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER, FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE, FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE progress (runid INTEGER, time REAL, PRIMARY KEY (runid, time), FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
INSERT INTO enums VALUES ('status', 0, 'Unknown status'), ('status', 1, 'Invalid start'), ('status', 2, 'Invalid goal'), ('status', 3, 'Unrecognized goal type'), ('status', 4, 'Timeout'), ('status', 5, 'Approximate solution'), ('status', 6, 'Exact solution'), ('status', 7, 'Crash'), ('status', 8, 'Unknown status');
)sql";

inline std::string report_string( const fs::path& db, const report_options& options = {} )
{
   std::ostringstream out;
   write_report( db.string(), out, options );
   return out.str();
}

inline void write_file( const fs::path& path, const std::string& text )
{
   std::ofstream file( path, std::ios::binary );
   file << text;
}

// check_html.py's exit code on the page and its output; -1 if python3 is missing.
inline int check_html( const std::string& html, const fs::path& scratch, std::string* output )
{
   // Debian's interpreter directly: version-manager shims cost seconds per call.
   const std::string python = fs::exists( "/usr/bin/python3" ) ? "/usr/bin/python3" : "python3";
   if( run_shell( "command -v " + python ).status != 0 ) {
      return -1;
   }
   const fs::path file = scratch / "check.html";
   write_file( file, html );
   benchlog::test::process_options o;
   o.merge_stderr = true;
   const auto r = run( { python, ( benchlog::test::source_dir() / "tests" / "analysis" / "report" / "check_html.py" ).string(), file.string() }, o );
   if( output != nullptr ) {
      *output = r.out;
   }
   return r.status;
}

// Well formed and self-contained, per check_html.py (skips if python3 is missing).
inline void expect_well_formed( const std::string& html, const fs::path& scratch )
{
   std::string output;
   const int rc = check_html( html, scratch, &output );
   if( rc == -1 ) {
      GTEST_SKIP() << "python3 not installed";
   }
   EXPECT_EQ( rc, 0 ) << output;
}

// The plots' download links: <a download="NAME" href="data:TYPE,PERCENT-ENCODED">.
struct download {
   std::string name;
   std::string media_type;
   std::string content;  // decoded
};

inline std::vector< download > downloads( const std::string& html )
{
   // By hand: std::regex recurses per character and overflows the stack on a long URI.
   std::vector< download > out;
   const std::string open = "<a download=\"";
   for( auto at = html.find( open ); at != std::string::npos; at = html.find( open, at + 1 ) ) {
      const auto name_end = html.find( '"', at + open.size() );
      const std::string href = "\" href=\"data:";
      if( name_end == std::string::npos || html.compare( name_end, href.size(), href ) != 0 ) {
         continue;
      }
      const auto comma = html.find( ',', name_end + href.size() );
      const auto end = html.find( '"', name_end + href.size() );
      if( comma == std::string::npos || end == std::string::npos || comma > end ) {
         continue;
      }
      download d{ html.substr( at + open.size(), name_end - at - open.size() ), html.substr( name_end + href.size(), comma - name_end - href.size() ), "" };
      for( std::size_t i = comma + 1; i < end; ++i ) {
         if( html[ i ] == '%' && i + 2 < end ) {
            d.content += static_cast< char >( std::stoi( html.substr( i + 1, 2 ), nullptr, 16 ) );
            i += 2;
         }
         else {
            d.content += html[ i ];
         }
      }
      out.push_back( std::move( d ) );
   }
   return out;
}

inline std::string unescape( const std::string& s )
{
   static const std::pair< const char*, const char* > entities[] = { { "&lt;", "<" }, { "&gt;", ">" }, { "&quot;", "\"" }, { "&#39;", "'" }, { "&amp;", "&" } };
   std::string out;
   for( std::size_t i = 0; i < s.size(); ) {
      bool replaced = false;
      for( const auto& [ entity, text ] : entities ) {
         const std::string e( entity );
         if( s.compare( i, e.size(), e ) == 0 ) {
            out += text;
            i += e.size();
            replaced = true;
            break;
         }
      }
      if( !replaced ) {
         out += s[ i++ ];
      }
   }
   return out;
}

// The data- attributes of the summary rows, per experiment section.
struct summary_row {
   std::string experiment;
   std::string version;
   std::string experiment_ids;                 // "3,5": the experiments rows of its section
   std::map< std::string, std::string > data;  // without the "data-" prefix, unescaped
};

inline std::vector< summary_row > summary_rows( const std::string& html )
{
   std::vector< summary_row > rows;
   const std::regex section( R"re(<section class="experiment" id="[^"]*" data-experiment="([^"]*)" data-version="([^"]*)" data-experiment-ids="([0-9,]*)")re" );
   const std::regex row( R"re(<tr( data-planner="[^"]*"[^>]*)>)re" );
   const std::regex attribute( R"re( data-([a-z0-9-]+)="([^"]*)")re" );
   struct section_start {
      std::size_t position;
      std::string experiment, version, ids;
   };
   std::vector< section_start > sections;
   for( auto it = std::sregex_iterator( html.begin(), html.end(), section ); it != std::sregex_iterator(); ++it ) {
      sections.push_back( { static_cast< std::size_t >( it->position() ), unescape( ( *it )[ 1 ] ), unescape( ( *it )[ 2 ] ), ( *it )[ 3 ] } );
   }
   for( auto it = std::sregex_iterator( html.begin(), html.end(), row ); it != std::sregex_iterator(); ++it ) {
      summary_row r;
      const auto position = static_cast< std::size_t >( it->position() );
      for( const auto& s : sections ) {
         if( s.position < position ) {
            r.experiment = s.experiment;
            r.version = s.version;
            r.experiment_ids = s.ids;
         }
      }
      const std::string attributes = ( *it )[ 1 ];
      for( auto a = std::sregex_iterator( attributes.begin(), attributes.end(), attribute ); a != std::sregex_iterator(); ++a ) {
         r.data[ ( *a )[ 1 ] ] = unescape( ( *a )[ 2 ] );
      }
      rows.push_back( std::move( r ) );
   }
   return rows;
}

inline std::size_t count( const std::string& text, const std::string& needle )
{
   std::size_t n = 0;
   for( std::size_t i = text.find( needle ); i != std::string::npos; i = text.find( needle, i + needle.size() ) ) {
      ++n;
   }
   return n;
}

}  // namespace benchlog::report::test
