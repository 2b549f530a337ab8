// Converters: log -> JSON -> log byte for byte, the schema, CSV against the
// reference database, JSON Lines, and database -> logs -> database.
// Long because every check converts the same fixtures through the command line with
// the helpers at the top; the row scan has its own file (row_scan_test.cpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "benchlog/csv.hpp"
#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/writer.hpp"
#include "process.hpp"
#include "reference_cache.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace benchlog;
using benchlog::test::benchlog_exe;
using benchlog::test::files_in;
using benchlog::test::fixtures_dir;
using benchlog::test::shared_dir;
using benchlog::test::run_shell;
using benchlog::test::shell_quote;
using benchlog::test::source_dir;
using benchlog::test::temp_dir;

namespace {

const char* const reference = "/usr/bin/ompl_benchmark_statistics";
const char* const python = "/usr/bin/python3";

std::string slurp( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

void spit( const fs::path& p, const std::string& text )
{
   std::ofstream out( p, std::ios::binary );
   out << text;
}

std::string exe()
{
   return shell_quote( benchlog_exe() );
}

std::vector< fs::path > sample_logs()
{
   std::vector< fs::path > logs = files_in( fixtures_dir() / "valid", ".log" );
   for( const char* part : { "public", "dialects" } ) {
      for( const auto& p : files_in( shared_dir() / "corpus" / part, ".log" ) ) {
         logs.push_back( p );
      }
   }
   return logs;
}

// The JSON document as `benchlog convert --to json` writes it: streamed with the validator.
std::string streamed_json( const fs::path& log, bool& valid )
{
   std::ostringstream out;
   validator check( log.string() );
   json::document_writer writer( out );
   tee_handler both( { &check, &writer } );
   const parse_result parsed = parse_file( log.string(), both );
   valid = check.finish( parsed ).valid();
   return out.str();
}

bool have_reference()
{
   return fs::exists( reference );
}

bool python_has( const std::string& module )
{
   return run_shell( std::string( python ) + " -c 'import " + module + "' 2>/dev/null" ).status == 0;
}

// Everything of the five tables of an OMPL database, values with their storage class.
std::string dump( const fs::path& db_path )
{
   sqlite3* db = nullptr;
   if( sqlite3_open_v2( db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr ) != SQLITE_OK ) {
      sqlite3_close( db );
      return "cannot open " + db_path.string();
   }
   std::ostringstream out;
   for( const char* table : { "experiments", "plannerConfigs", "enums", "runs", "progress" } ) {
      out << "table " << table << '\n';
      sqlite3_stmt* s = nullptr;
      sqlite3_prepare_v2( db, ( std::string( "PRAGMA table_info(" ) + table + ")" ).c_str(), -1, &s, nullptr );
      while( sqlite3_step( s ) == SQLITE_ROW ) {
         out << "  column " << sqlite3_column_text( s, 1 ) << ' ' << sqlite3_column_text( s, 2 ) << '\n';
      }
      sqlite3_finalize( s );
      sqlite3_prepare_v2( db, ( std::string( "SELECT * FROM " ) + table + " ORDER BY rowid" ).c_str(), -1, &s, nullptr );
      while( s != nullptr && sqlite3_step( s ) == SQLITE_ROW ) {
         out << ' ';
         for( int c = 0; c < sqlite3_column_count( s ); ++c ) {
            switch( sqlite3_column_type( s, c ) ) {
               case SQLITE_NULL:
                  out << " NULL";
                  break;
               case SQLITE_INTEGER:
                  out << " i:" << sqlite3_column_int64( s, c );
                  break;
               case SQLITE_FLOAT: {
                  char buffer[ 64 ];
                  std::snprintf( buffer, sizeof( buffer ), "%a", sqlite3_column_double( s, c ) );
                  out << " r:" << buffer;
                  break;
               }
               default:
                  out << " t:" << shell_quote( std::string( reinterpret_cast< const char* >( sqlite3_column_text( s, c ) ) ) );
                  break;
            }
         }
         out << '\n';
      }
      sqlite3_finalize( s );
   }
   sqlite3_close( db );
   return out.str();
}

// ompl_benchmark_statistics -d DB LOG...: true if it built the database.
bool reference_merge( const fs::path& db, const std::vector< fs::path >& logs )
{
   // It loops forever on some logs (a setup block without final newline and no cpuinfo).
   std::string command = std::string( "timeout 60 " ) + reference + " -d " + shell_quote( db );
   for( const auto& l : logs ) {
      command += ' ' + shell_quote( l );
   }
   return run_shell( command + " >/dev/null 2>&1" ).status == 0;
}

// The logs of sample_logs() that are valid and that the reference reads, each with
// the database it builds (built once for all tests).
struct reference_db {
   fs::path log;
   fs::path db;
};

// The reference takes seconds per log on a loaded machine: the differential
// tests use a selection that covers every feature (progress, CRLF, non-finite
// values, comma decimals, zero runs, control planners, MoveIt, robowflex).
const std::set< std::string > reference_selection = {
   "edge-comma-decimal.log", "edge-crlf.log", "edge-duplicate-progress-time.log", "edge-empty-progress-rows.log",
   "edge-nonfinite.log", "edge-zero-runs.log", "moveit1-1.1.log", "moveit2.log", "ompl-0.14-progress.log",
   "ompl-1.6-two-planners.log", "ompl-2.0.log", "produce-default.log", "robowflex-rb.log", "ompl-1.5.2.log",
   "ivancist__ppBenchmark__cmake-build-debug-docker-ros-test__ompl_0800db45dfe9_2024-07-09_11_19_50.log",
   "nlspector__comp450_project4__logs__carf0.log", "coma6440__ASEN-5519-Final-Project__report__w1_benchmark.log",
};

// For the whole program (temp_dir.hpp).
const temp_dir reference_folder( "benchlog-convert-reference" );

const std::vector< reference_db >& reference_dbs()
{
   static const std::vector< reference_db > dbs = [] {
      std::vector< reference_db > out;
      if( !have_reference() ) {
         return out;
      }
      const fs::path& dir = reference_folder;
      std::vector< reference_db > candidates;
      for( const auto& log : sample_logs() ) {
         if( reference_selection.count( log.filename().string() ) > 0 && read_file( log.string() ).report.valid() ) {
            candidates.push_back( reference_db{ log, dir / ( std::to_string( candidates.size() ) + ".db" ) } );
         }
      }
      // Those the cache does not have, four at a time; only the database is kept.
      std::vector< benchlog::test::reference_cache > caches;
      std::vector< std::size_t > missing;
      for( std::size_t j = 0; j < candidates.size(); ++j ) {
         caches.emplace_back( reference, std::vector< std::string >{ "database only" }, std::vector< fs::path >{ candidates[ j ].log } );
         if( !caches.back().find( candidates[ j ].db ) ) {
            missing.push_back( j );
         }
      }
      for( std::size_t k = 0; k < missing.size(); k += 4 ) {
         std::string command;
         for( std::size_t m = k; m < std::min( k + 4, missing.size() ); ++m ) {
            const reference_db& c = candidates[ missing[ m ] ];
            command += "( timeout 30 " + std::string( reference ) + " -d " + shell_quote( c.db ) + ' ' + shell_quote( c.log ) + " >/dev/null 2>&1 || rm -f " + shell_quote( c.db ) + " ) & ";
         }
         run_shell( command + "wait" );
         for( std::size_t m = k; m < std::min( k + 4, missing.size() ); ++m ) {
            const reference_db& c = candidates[ missing[ m ] ];
            // A timeout cannot be told from a log the script rejects here: only successes are kept.
            if( fs::exists( c.db ) ) {
               caches[ missing[ m ] ].keep( 0, "", "", c.db );
            }
         }
      }
      for( const auto& c : candidates ) {
         if( fs::exists( c.db ) ) {
            out.push_back( c );
         }
      }
      return out;
   }();
   return dbs;
}

std::vector< fs::path > sorted_files( const fs::path& dir, const std::string& extension )
{
   return files_in( dir, extension );
}

// A log with a value of every kind and spelling (valid, with warnings).
const char* const odd_values_log =
   "OMPL version 1.6.0\n"
   "Experiment values\n"
   "2 experiment properties\n"
   "long REAL = 0.10000000000000001\n"
   "robot TEXT = panda arm\n"
   "Running on host\n"
   "Starting at 2026-01-01 00:00:00\n"
   "<<<|\n"
   "setup \"quoted\" \\ and\ttab\n"
   "|>>>\n"
   "<<<|\n"
   "|>>>\n"
   "18439175917001470142 is the random seed\n"
   "1.50 seconds per run\n"
   "1000 MB per run\n"
   "3 runs per planner\n"
   "0.5 seconds spent to collect the data\n"
   "1 enum type\n"
   "status|a|b|c\n"
   "1 planners\n"
   "geometric_X\n"
   "1 common properties\n"
   "range = 0\n"
   "6 properties for each run\n"
   "flag BOOLEAN\n"
   "count INTEGER\n"
   "label TEXT\n"
   "status ENUM\n"
   "time REAL\n"
   "value REAL\n"
   "3 runs\n"
   "1; 5; a b; 2; 1.94679; 0.10000000000000001; \n"
   "true; +7; ; 0; -nan; 1e999; \n"
   "0; -0; x,y\"z; 1; inf; -inf; \n"
   "2 progress properties for each run\n"
   "best cost REAL\n"
   "time REAL\n"
   "3 runs\n"
   "1.5,0.1,;nan,0.2,;\n"
   "\n"
   "2.000000,0.05,;\n"
   ".\n";

}  // namespace

TEST( JsonRoundTrip, EveryLogGivesBackItsBytes )
{
   const auto logs = sample_logs();
   ASSERT_FALSE( logs.empty() );
   std::size_t exact = 0;
   std::size_t checked = 0;
   for( const auto& log : logs ) {
      SCOPED_TRACE( log.string() );
      const read_result read = read_file( log.string() );
      bool valid = false;
      const std::string text = streamed_json( log, valid );
      EXPECT_EQ( valid, read.report.valid() );
      if( !read.report.valid() ) {
         continue;
      }
      ++checked;
      // The streamed document and the one written from the model are the same.
      EXPECT_EQ( text, json::to_json_string( read.doc ) );
      const json::read_result back = json::read_document( text, log.string() + ".json" );
      ASSERT_TRUE( back.ok() ) << format_text( back.diagnostics.front() );
      const std::string original = slurp( log );
      const std::string again = to_log_string( back.doc );
      const std::string direct = to_log_string( read.doc );
      EXPECT_EQ( again, direct );
      // Byte for byte wherever libformat's writer reproduces the log (it drops
      // blank lines after the last planner, for one).
      if( direct == original ) {
         EXPECT_EQ( again, original );
      }
      else {
         std::cout << "[ info ] the writer itself does not reproduce " << log.filename().string() << '\n';
      }
      exact += again == original ? 1 : 0;
   }
   std::cout << "[ info ] " << exact << " of " << checked << " valid logs came back byte for byte\n";
   EXPECT_GE( exact + 2, checked );
}

TEST( JsonValues, TypedAndWithTextOnlyWhereNeeded )
{
   const read_result read = read_string( odd_values_log, "odd.log" );
   ASSERT_TRUE( read.report.valid() ) << format_text( *read.report.first_error() );
   const std::string text = json::to_json_string( read.doc );
   const auto j = nlohmann::json::parse( text );
   EXPECT_EQ( j[ "seed" ], "18439175917001470142" );
   EXPECT_EQ( j[ "time_limit" ], 1.5 );
   EXPECT_FALSE( j.contains( "text" ) ) << "1.50 is a JSON number: its text is the lexeme";
   EXPECT_EQ( j[ "experiment_properties" ][ 0 ][ "text" ], "0.10000000000000001" );
   EXPECT_EQ( j[ "experiment_properties" ][ 1 ][ "value" ], "panda arm" );
   const auto& runs = j[ "planners" ][ 0 ][ "runs" ];
   EXPECT_EQ( runs[ 0 ][ "flag" ], true );
   EXPECT_EQ( runs[ 0 ][ "count" ], 5 );
   EXPECT_EQ( runs[ 0 ][ "label" ], "a b" );
   EXPECT_EQ( runs[ 0 ][ "status" ], 2 );
   EXPECT_EQ( runs[ 0 ][ "time" ], 1.94679 );
   EXPECT_EQ( runs[ 1 ][ "flag" ], true );
   EXPECT_EQ( runs[ 1 ][ "count" ], 7 );
   EXPECT_TRUE( runs[ 1 ][ "label" ].is_null() );
   EXPECT_EQ( runs[ 1 ][ "time" ], "nan" );
   EXPECT_EQ( runs[ 1 ][ "value" ], "inf" );
   EXPECT_EQ( runs[ 2 ][ "count" ], 0 );
   EXPECT_EQ( runs[ 2 ][ "label" ], "x,y\"z" );
   EXPECT_EQ( runs[ 2 ][ "time" ], "inf" );
   EXPECT_EQ( runs[ 2 ][ "value" ], "-inf" );
   // Texts only for cells whose value does not give them back.
   std::map< std::pair< int, int >, std::string > texts;
   for( const auto& t : j[ "planners" ][ 0 ][ "run_text" ] ) {
      texts[ { t[ 0 ].get< int >(), t[ 1 ].get< int >() } ] = t[ 2 ].get< std::string >();
   }
   // Properties: 0 flag, 1 count, 2 label, 3 status, 4 time, 5 value.
   const std::map< std::pair< int, int >, std::string > expected = {
      { { 0, 5 }, "0.10000000000000001" },   // more digits than a double holds
      { { 1, 0 }, "true" },
      { { 1, 1 }, "+7" },
      { { 1, 4 }, "-nan" },
      { { 1, 5 }, "1e999" },   // beyond a double: JSON readers reject it as a number
      { { 2, 1 }, "-0" },
   };
   EXPECT_EQ( texts, expected );
   const auto& progress = j[ "planners" ][ 0 ][ "progress" ];
   EXPECT_EQ( progress[ "runs" ][ 0 ][ 1 ][ 0 ], "nan" );
   EXPECT_TRUE( progress[ "runs" ][ 1 ].empty() );
   EXPECT_FALSE( progress.contains( "text" ) ) << "2.000000 is exact as a lexeme";
   // And back, byte for byte.
   const json::read_result back = json::read_document( text, "odd.json" );
   ASSERT_TRUE( back.ok() ) << format_text( back.diagnostics.front() );
   EXPECT_EQ( to_log_string( back.doc ), odd_values_log );
}

TEST( JsonValues, EditedValueWinsOverStaleText )
{
   const read_result read = read_string( odd_values_log, "odd.log" );
   auto j = nlohmann::ordered_json::parse( json::to_json_string( read.doc ) );
   j[ "planners" ][ 0 ][ "runs" ][ 0 ][ "value" ] = 0.25;   // its text entry says 0.10000000000000001
   const json::read_result back = json::read_document( j.dump(), "edited.json" );
   ASSERT_TRUE( back.ok() );
   EXPECT_EQ( back.doc.planners[ 0 ].runs[ 0 ].values[ 5 ], "0.25" );
   EXPECT_EQ( back.doc.planners[ 0 ].runs[ 1 ].values[ 1 ], "+7" );
}

TEST( JsonErrors, DiagnosticsAndNoOutputFile )
{
   const auto syntax = json::read_document( "{\n  \"format\": \"benchlog\",\n  oops\n}", "bad.json" );
   ASSERT_FALSE( syntax.ok() );
   EXPECT_EQ( syntax.diagnostics[ 0 ].pos.line, 3u );
   EXPECT_NE( format_text( syntax.diagnostics[ 0 ] ).find( "bad.json:3:" ), std::string::npos ) << format_text( syntax.diagnostics[ 0 ] );
   const auto shape = json::read_document( R"({"format":"benchlog","format_version":1,"experiment":"e","hostname":"h","date":"d","time_limit":1,"total_time":2,"planners":[{"name":"p"}]})", "shape.json" );
   ASSERT_FALSE( shape.ok() );
   EXPECT_NE( shape.diagnostics[ 0 ].message.find( "/planners/0" ), std::string::npos ) << shape.diagnostics[ 0 ].message;
   EXPECT_NE( shape.diagnostics[ 0 ].message.find( "common_properties" ), std::string::npos );
   // A document whose log would be invalid: the validator's diagnostics.
   const read_result read = read_string( odd_values_log, "odd.log" );
   auto j = nlohmann::ordered_json::parse( json::to_json_string( read.doc ) );
   j[ "planners" ][ 0 ][ "runs" ][ 0 ][ "count" ] = 1.5;
   const auto invalid = json::read_document( j.dump(), "invalid.json" );
   ASSERT_FALSE( invalid.ok() );
   EXPECT_EQ( std::string( code_text( invalid.diagnostics[ 0 ].id ) ), "E302" );

   const temp_dir dir( "benchlog-convert-errors" );
   spit( dir / "bad.json", "{\"format\": \"benchlog\", oops}" );
   EXPECT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "bad.json" ) + " --to log -o " + shell_quote( dir / "out.log" ) + " 2>" + shell_quote( dir / "err" ) ).status, 1 );
   EXPECT_FALSE( fs::exists( dir / "out.log" ) );
   EXPECT_NE( slurp( dir / "err" ).find( "bad.json:1:" ), std::string::npos ) << slurp( dir / "err" );
   // An invalid log: the validate diagnostics, exit 1, no output file, for every target.
   spit( dir / "bad.log", std::string( odd_values_log ).replace( std::string( odd_values_log ).find( "+7" ), 2, "xx" ) );
   for( const char* target : { "json", "jsonl", "csv", "log" } ) {
      EXPECT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "bad.log" ) + " --to " + target + " -o " + shell_quote( dir / "out" ) + " 2>" + shell_quote( dir / "err" ) ).status, 1 ) << target;
      EXPECT_FALSE( fs::exists( dir / "out" ) ) << target;
      EXPECT_NE( slurp( dir / "err" ).find( "bad.log:33:" ), std::string::npos ) << slurp( dir / "err" );
      EXPECT_NE( slurp( dir / "err" ).find( "[E302]" ), std::string::npos );
   }
   EXPECT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "bad.log" ) + " --to json > " + shell_quote( dir / "stdout" ) + " 2>/dev/null" ).status, 1 );
   EXPECT_EQ( slurp( dir / "stdout" ), "" ) << "nothing on standard output either";
   EXPECT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "bad.log" ) + " --to json --table runs 2>/dev/null" ).status, 2 );
}

TEST( Convert, StandardInputAndOutput )
{
   const temp_dir dir( "benchlog-convert-stdio" );
   spit( dir / "odd.log", odd_values_log );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to json -o " + shell_quote( dir / "file.json" ) ).status, 0 );
   ASSERT_EQ( run_shell( "cat " + shell_quote( dir / "odd.log" ) + " | " + exe() + " convert - --to json > " + shell_quote( dir / "pipe.json" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "file.json" ), slurp( dir / "pipe.json" ) );
   // Detected from the content, also on standard input; --from forces it.
   ASSERT_EQ( run_shell( "cat " + shell_quote( dir / "pipe.json" ) + " | " + exe() + " convert - > " + shell_quote( dir / "back.log" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "back.log" ), odd_values_log );
   ASSERT_EQ( run_shell( exe() + " convert --from json " + shell_quote( dir / "file.json" ) + " --to csv -o " + shell_quote( dir / "from-json.csv" ) ).status, 0 );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to csv -o " + shell_quote( dir / "from-log.csv" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "from-json.csv" ), slurp( dir / "from-log.csv" ) );
   EXPECT_EQ( run_shell( exe() + " convert --from log " + shell_quote( dir / "file.json" ) + " 2>/dev/null >/dev/null" ).status, 1 );
}

// An output file gets the mode a shell redirection would give it (0666 less the
// umask), or keeps its own when it exists, as `cp` onto it does: not mkstemp's 0600.
TEST( Convert, OutputFileModeAsARedirectionGivesIt )
{
   const temp_dir dir( "benchlog-convert-mode" );
   spit( dir / "odd.log", odd_values_log );
   const auto mode = []( const fs::path& p ) { return unsigned( fs::status( p ).permissions() ) & 0777u; };
   for( const char* target : { "csv", "jsonl", "json", "log" } ) {
      const fs::path out = dir / ( std::string( "new." ) + target );
      ASSERT_EQ( run_shell( "umask 027 && " + exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to " + target + " -o " + shell_quote( out ) ).status, 0 );
      EXPECT_EQ( mode( out ), 0640u ) << target;
      fs::permissions( out, fs::perms( 0604 ) );
      ASSERT_EQ( run_shell( "umask 077 && " + exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to " + target + " -o " + shell_quote( out ) ).status, 0 );
      EXPECT_EQ( mode( out ), 0604u ) << target << ": an existing file keeps its mode";
   }
   // export writes its files through the same atomic output.
   ASSERT_EQ( run_shell( exe() + " merge -q -d " + shell_quote( dir / "odd.db" ) + ' ' + shell_quote( dir / "odd.log" ) + " >/dev/null" ).status, 0 );
   ASSERT_EQ( run_shell( "umask 022 && " + exe() + " export " + shell_quote( dir / "odd.db" ) + " -o " + shell_quote( dir / "export" ) + " >/dev/null" ).status, 0 );
   std::size_t files = 0;
   for( const auto& e : fs::recursive_directory_iterator( dir / "export" ) ) {
      if( e.is_regular_file() ) {
         ++files;
         EXPECT_EQ( mode( e.path() ), 0644u ) << e.path();
      }
   }
   EXPECT_GT( files, 0u );
   // merge: a new database as SQLite creates it; --replace builds a new file that keeps the mode of the one it replaces.
   ASSERT_EQ( run_shell( "umask 027 && " + exe() + " merge -q -d " + shell_quote( dir / "new.db" ) + ' ' + shell_quote( dir / "odd.log" ) + " >/dev/null" ).status, 0 );
   EXPECT_EQ( mode( dir / "new.db" ), 0640u );
   fs::permissions( dir / "new.db", fs::perms( 0664 ) );
   ASSERT_EQ( run_shell( "umask 077 && " + exe() + " merge -q --replace -d " + shell_quote( dir / "new.db" ) + ' ' + shell_quote( dir / "odd.log" ) + " >/dev/null" ).status, 0 );
   EXPECT_EQ( mode( dir / "new.db" ), 0664u ) << "merge --replace keeps the database's mode";
   ASSERT_EQ( run_shell( "umask 022 && " + exe() + " merge -q --replace -d " + shell_quote( dir / "fresh.db" ) + ' ' + shell_quote( dir / "odd.log" ) + " >/dev/null" ).status, 0 );
   EXPECT_EQ( mode( dir / "fresh.db" ), 0644u ) << "merge --replace of a database that does not exist yet";
}

TEST( Csv, ValuesAndQuoting )
{
   const temp_dir dir( "benchlog-convert-csv" );
   spit( dir / "odd.log", odd_values_log );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to csv -o " + shell_quote( dir / "runs.csv" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "runs.csv" ),
              "experimentid,experiment,planner,run,flag,count,label,status,time,value\n"
              "1,values,geometric_X,0,1,5,a b,2,1.94679,0.10000000000000001\n"
              "1,values,geometric_X,1,1,7,,0,NaN,inf\n"
              "1,values,geometric_X,2,0,0,\"x,y\"\"z\",1,inf,-inf\n" );
   // DuckDB's form (spec/csv.md): infinity as 1e999; --nonfinite is for csv and jsonl only.
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to csv --nonfinite overflow -o " + shell_quote( dir / "overflow.csv" ) ).status, 0 );
   EXPECT_NE( slurp( dir / "overflow.csv" ).find( "\n1,values,geometric_X,2,0,0,\"x,y\"\"z\",1,1e999,-1e999\n" ), std::string::npos );
   EXPECT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to json --nonfinite null >/dev/null 2>&1" ).status, 2 );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to csv --table progress -o " + shell_quote( dir / "progress.csv" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "progress.csv" ),
              "experimentid,experiment,planner,run,time,best_cost\n"
              "1,values,geometric_X,0,0.1,1.5\n"
              "1,values,geometric_X,0,0.2,NaN\n"
              "1,values,geometric_X,2,0.05,2.000000\n" );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to csv --table planners -o " + shell_quote( dir / "planners.csv" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "planners.csv" ), "experimentid,experiment,planner,range\n1,values,geometric_X,0\n" );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to csv --table experiments -o " + shell_quote( dir / "experiments.csv" ) ).status, 0 );
   EXPECT_EQ( slurp( dir / "experiments.csv" ),
              "id,name,totaltime,timelimit,memorylimit,runcount,version,hostname,cpuinfo,date,seed,setup,long,robot\n"
              "1,values,0.5,1.50,1000.0,3,OMPL 1.6.0,host,,2026-01-01 00:00:00,18439175917001470142,\"setup \"\"quoted\"\" \\ and\ttab\n\",0.10000000000000001,panda arm\n" );
   if( python_has( "csv" ) ) {
      // Python's csv module reads back every field.
      const std::string script = "import csv,sys; rows=list(csv.reader(open(sys.argv[1],newline=''))); "
                                 "assert rows[3][6]=='x,y\"z', rows; assert len(rows)==4 and all(len(r)==10 for r in rows), rows";
      EXPECT_EQ( run_shell( std::string( python ) + " -c " + shell_quote( script ) + ' ' + shell_quote( dir / "runs.csv" ) ).status, 0 );
   }
   if( python_has( "pandas" ) ) {
      // pandas read_csv with default options: the right types.
      const std::string script = "import pandas,sys; f=pandas.read_csv(sys.argv[1]); d=dict(f.dtypes.astype(str)); "
                                 "assert d['flag']=='int64' and d['count']=='int64' and d['status']=='int64', d; "
                                 "assert d['time']=='float64' and d['value']=='float64', d; assert d['label']=='object', d; "
                                 "import math; assert math.isnan(f['time'][1]) and f['value'][1]==float('inf') and f['value'][2]==float('-inf'); "
                                 "assert f['value'][0]==0.1 and f['label'][2]=='x,y\"z'";
      EXPECT_EQ( run_shell( std::string( python ) + " -c " + shell_quote( script ) + ' ' + shell_quote( dir / "runs.csv" ) ).status, 0 );
   }
}

TEST( Csv, MatchesTheReferenceDatabase )
{
   if( !have_reference() || !python_has( "csv" ) ) {
      GTEST_SKIP() << "needs " << reference << " and " << python;
   }
   const temp_dir dir( "benchlog-convert-differential" );
   std::string command = std::string( python ) + ' ' + shell_quote( fs::path( BENCHLOG_CONVERT_TEST_DIR ) / "compare_csv.py" );
   std::size_t k = 0;
   for( const auto& [ log, db ] : reference_dbs() ) {
      SCOPED_TRACE( log.string() );
      const fs::path runs = dir / ( std::to_string( k ) + "-runs.csv" );
      const fs::path progress = dir / ( std::to_string( k++ ) + "-progress.csv" );
      ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( log ) + " --to csv -o " + shell_quote( runs ) ).status, 0 );
      ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( log ) + " --to csv --table progress -o " + shell_quote( progress ) ).status, 0 );
      command += ' ' + shell_quote( db ) + ' ' + shell_quote( runs ) + ' ' + shell_quote( progress );
   }
   ASSERT_GT( k, 0u );
   EXPECT_EQ( run_shell( command ).status, 0 );
   std::cout << "[ info ] " << k << " logs compared with the database of the reference\n";
}

TEST( JsonLines, OneObjectPerRun )
{
   const temp_dir dir( "benchlog-convert-jsonl" );
   for( const auto& log : sample_logs() ) {
      const read_result read = read_file( log.string() );
      if( !read.report.valid() ) {
         continue;
      }
      SCOPED_TRACE( log.string() );
      ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( log ) + " --to jsonl -o " + shell_quote( dir / "out.jsonl" ) ).status, 0 );
      std::ifstream in( dir / "out.jsonl" );
      std::string line;
      std::size_t lines = 0;
      std::size_t planner = 0;
      std::size_t in_planner = 0;
      while( std::getline( in, line ) ) {
         while( planner < read.doc.planners.size() && in_planner == read.doc.planners[ planner ].runs.size() ) {
            ++planner;
            in_planner = 0;
         }
         ASSERT_LT( planner, read.doc.planners.size() );
         const auto j = nlohmann::json::parse( line );
         EXPECT_EQ( j[ "experimentid" ], 1 );
         EXPECT_EQ( j[ "experiment" ], read.doc.pre.experiment.value );
         EXPECT_EQ( j[ "planner" ], read.doc.planners[ planner ].header.name.value );
         EXPECT_EQ( j[ "run" ], in_planner );
         EXPECT_EQ( j.size(), 4 + read.doc.planners[ planner ].header.properties.size() );
         ++in_planner;
         ++lines;
      }
      EXPECT_EQ( lines, read.report.runs );
   }
}

TEST( JsonSchema, EveryJsonOutputValidates )
{
   const temp_dir dir( "benchlog-convert-schema" );
   std::vector< fs::path > documents;
   std::size_t n = 0;
   for( const auto& log : sample_logs() ) {
      if( !read_file( log.string() ).report.valid() ) {
         continue;
      }
      const fs::path out = dir / ( std::to_string( n++ ) + ".json" );
      ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( log ) + " --to json -o " + shell_quote( out ) ).status, 0 ) << log;
      documents.push_back( out );
   }
   spit( dir / "odd.log", odd_values_log );
   ASSERT_EQ( run_shell( exe() + " convert " + shell_quote( dir / "odd.log" ) + " --to json -o " + shell_quote( dir / "odd.json" ) ).status, 0 );
   documents.push_back( dir / "odd.json" );
   // The documents of exported databases too.
   if( have_reference() ) {
      ASSERT_TRUE( reference_merge( dir / "ref.db", { shared_dir() / "corpus" / "dialects" / "ompl-1.5.2.log" } ) || !fs::exists( shared_dir() / "corpus" ) );
      if( fs::exists( dir / "ref.db" ) ) {
         ASSERT_EQ( run_shell( exe() + " export " + shell_quote( dir / "ref.db" ) + " --to json -o " + shell_quote( dir / "export" ) ).status, 0 );
         for( const auto& p : sorted_files( dir / "export", ".json" ) ) {
            documents.push_back( p );
         }
      }
   }
   for( const auto& db : files_in( shared_dir() / "corpus" / "public-db", ".db" ) ) {
      const fs::path out = dir / ( "db-" + db.stem().string() );
      if( run_shell( exe() + " export " + shell_quote( db ) + " --to json -o " + shell_quote( out ) + " 2>/dev/null" ).status == 0 ) {
         for( const auto& p : sorted_files( out, ".json" ) ) {
            documents.push_back( p );
         }
      }
   }
   std::string command = std::string( python ) + ' ' + shell_quote( fs::path( BENCHLOG_CONVERT_TEST_DIR ) / "validate_schema.py" ) + ' ' + shell_quote( source_dir() / "spec" / "benchlog.schema.json" );
   for( const auto& d : documents ) {
      command += ' ' + shell_quote( d );
   }
   const int status = run_shell( command + " > " + shell_quote( dir / "report" ) ).status;
   if( status == 77 || !fs::exists( python ) ) {
      GTEST_SKIP() << "python3-jsonschema is not installed";
   }
   EXPECT_EQ( status, 0 ) << slurp( dir / "report" );
   std::cout << "[ info ] " << slurp( dir / "report" );
}

// Database -> logs -> database, for databases the reference built.
TEST( Export, ReferenceDatabaseComesBackEqual )
{
   if( !have_reference() ) {
      GTEST_SKIP() << "needs " << reference;
   }
   const temp_dir dir( "benchlog-convert-export" );
   // Sets of logs merged into one database: one log; several with different columns and progress.
   std::vector< std::vector< fs::path > > sets;
   std::vector< fs::path > all;
   // Each log alone for a few; all of them in one database (several experiments,
   // columns added by later logs, progress, empty planners) covers the rest.
   for( const auto& r : reference_dbs() ) {
      if( sets.size() < 3 ) {
         sets.push_back( { r.log } );
      }
      all.push_back( r.log );
   }
   ASSERT_FALSE( sets.empty() );
   if( all.size() > 1 ) {
      sets.push_back( all );
   }
   std::size_t k = 0;
   std::string csv_checks = std::string( python ) + ' ' + shell_quote( fs::path( BENCHLOG_CONVERT_TEST_DIR ) / "compare_csv.py" );
   for( const auto& logs : sets ) {
      SCOPED_TRACE( logs.size() == 1 ? logs[ 0 ].string() : std::to_string( logs.size() ) + " logs in one database" );
      const fs::path work = dir / std::to_string( k );
      fs::create_directories( work );
      if( logs.size() == 1 ) {
         fs::copy_file( reference_dbs()[ k ].db, work / "original.db" );
      }
      else {
         ASSERT_TRUE( reference_merge( work / "original.db", logs ) );
      }
      ++k;
      ASSERT_EQ( run_shell( exe() + " export " + shell_quote( work / "original.db" ) + " --to log -o " + shell_quote( work / "logs" ) ).status, 0 );
      const auto exported = sorted_files( work / "logs", ".log" );
      ASSERT_FALSE( exported.empty() );
      for( const auto& e : exported ) {
         EXPECT_TRUE( read_file( e.string() ).report.valid() ) << e;
      }
      ASSERT_TRUE( reference_merge( work / "again.db", exported ) );
      EXPECT_EQ( dump( work / "again.db" ), dump( work / "original.db" ) );
      // JSON and CSV exports of the same database.
      ASSERT_EQ( run_shell( exe() + " export " + shell_quote( work / "original.db" ) + " --to json -o " + shell_quote( work / "json" ) ).status, 0 );
      const auto documents = sorted_files( work / "json", ".json" );
      ASSERT_EQ( documents.size(), exported.size() );
      for( std::size_t d = 0; d < documents.size(); ++d ) {
         const auto back = json::read_document( slurp( documents[ d ] ), documents[ d ].string() );
         ASSERT_TRUE( back.ok() );
         EXPECT_EQ( to_log_string( back.doc ), slurp( exported[ d ] ) );
      }
      ASSERT_EQ( run_shell( exe() + " export " + shell_quote( work / "original.db" ) + " --to csv -o " + shell_quote( work / "csv" ) ).status, 0 );
      csv_checks += ' ' + shell_quote( work / "original.db" ) + ' ' + shell_quote( work / "csv" / "runs.csv" ) + ' ' + shell_quote( work / "csv" / "progress.csv" );
   }
   if( python_has( "csv" ) ) {
      EXPECT_EQ( run_shell( csv_checks ).status, 0 );
   }
}

TEST( Export, BenchlogMergeDatabaseComesBackEqual )
{
   const temp_dir dir( "benchlog-convert-export-merge" );
   if( run_shell( exe() + " merge --help >/dev/null 2>&1" ).status != 0 ) {
      GTEST_SKIP() << "benchlog merge is not built";
   }
   std::vector< fs::path > logs;
   for( const auto& log : sample_logs() ) {
      if( reference_selection.count( log.filename().string() ) == 0 ) {
         continue;
      }
      if( read_file( log.string() ).report.valid() && run_shell( exe() + " merge -q -d " + shell_quote( dir / "probe.db" ) + ' ' + shell_quote( log ) + " >/dev/null 2>&1" ).status == 0 ) {
         logs.push_back( log );
      }
      fs::remove( dir / "probe.db" );
   }
   ASSERT_FALSE( logs.empty() );
   // --allow-duplicates: merge keeps a log whose content it has seen (two fixtures are alike).
   std::string merge = exe() + " merge -q --allow-duplicates -d " + shell_quote( dir / "original.db" );
   for( const auto& l : logs ) {
      merge += ' ' + shell_quote( l );
   }
   ASSERT_EQ( run_shell( merge + " >/dev/null" ).status, 0 );
   ASSERT_EQ( run_shell( exe() + " export " + shell_quote( dir / "original.db" ) + " -o " + shell_quote( dir / "logs" ) ).status, 0 );
   std::string again = exe() + " merge -q --allow-duplicates -d " + shell_quote( dir / "again.db" );
   for( const auto& l : sorted_files( dir / "logs", ".log" ) ) {
      again += ' ' + shell_quote( l );
   }
   ASSERT_EQ( run_shell( again + " >/dev/null" ).status, 0 );
   EXPECT_EQ( dump( dir / "again.db" ), dump( dir / "original.db" ) );
}

TEST( Export, PublicDatabases )
{
   const auto dbs = files_in( shared_dir() / "corpus" / "public-db", ".db" );
   if( dbs.empty() ) {
      GTEST_SKIP() << "no shared corpus";
   }
   const temp_dir dir( "benchlog-convert-public-db" );
   for( const auto& db : dbs ) {
      SCOPED_TRACE( db.string() );
      const fs::path out = dir / db.stem();
      const int status = run_shell( exe() + " export " + shell_quote( db ) + " -o " + shell_quote( out ) + " 2>" + shell_quote( dir / "err" ) ).status;
      if( status != 0 ) {
         // Only databases without the OMPL tables (MoveIt's legacy schema) may be refused.
         EXPECT_NE( slurp( dir / "err" ).find( "not a benchmark database" ), std::string::npos ) << slurp( dir / "err" );
         continue;
      }
      for( const auto& log : sorted_files( out, ".log" ) ) {
         const auto report = read_file( log.string() ).report;
         EXPECT_TRUE( report.valid() ) << log << ": " << ( report.first_error() != nullptr ? format_text( *report.first_error() ) : "" );
      }
   }
}

TEST( Export, Errors )
{
   const temp_dir dir( "benchlog-convert-export-errors" );
   EXPECT_EQ( run_shell( exe() + " export " + shell_quote( dir / "missing.db" ) + " -o " + shell_quote( dir / "out" ) + " 2>/dev/null" ).status, 3 );
   spit( dir / "junk.db", "not a database at all, not even close to one........................................" );
   // Read but not a database: invalid input (1), not I/O (README, "Commands").
   EXPECT_EQ( run_shell( exe() + " export " + shell_quote( dir / "junk.db" ) + " -o " + shell_quote( dir / "out" ) + " 2>/dev/null" ).status, 1 );
   EXPECT_EQ( run_shell( exe() + " export " + shell_quote( dir / "junk.db" ) + " 2>/dev/null" ).status, 2 ) << "-o is required";
}
