// The writer API for outside libraries (benchlog/log_writer.hpp): OMPL's exact
// layout, value formatting, and rejection of what would make a broken log.
#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <tuple>
#include <sqlite3.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>

#include "benchlog/document.hpp"
#include "benchlog/log_writer.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "process.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using benchlog::log_writer;
using benchlog::planner_status;
using benchlog::property_type;

std::string slurp( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   return std::string( ( std::istreambuf_iterator< char >( in ) ), std::istreambuf_iterator< char >() );
}

log_writer fixed_header( const std::string& name = "unit" )
{
   log_writer log( name );
   log.set_library( "toyplan", "2.1.0" ).set_host( "testhost" ).set_date( "2026-01-02 03:04:05" ).set_seed( 7 ).set_time_limit( 1.5 ).set_memory_limit( 512 ).set_total_time( 12.25 );
   return log;
}

// The whole layout, byte for byte: sorted property unions, empty cells, "; "
// after every value, progress samples "a,b,;", a run without samples.
TEST( log_writer, layout )
{
   log_writer log = fixed_header();
   log.set_property( "map size", 32 ).set_property( "robot", "disc" ).set_setup( "no newline at the end" );
   auto planner = log.add_planner( "toy_Walk", { { "range", 0.5 }, { "bias", 1 } } );
   planner.add_run( { { "time", 0.25 }, { "solved", true }, { "path length", 3.5 } } ).set_status( planner_status::exact_solution ).add_progress( 0.1, { { "best cost", 4.0 } } ).add_progress( 0.2, { { "best cost", 3.5 } } );
   planner.add_run( { { "time", 1.5 }, { "solved", false } } ).set_status( planner_status::timeout );
   log.add_planner( "toy_Other" ).add_run( { { "time REAL", "0.125" }, { "nodes INTEGER", 10 } } );

   const std::string expected =
      "toyplan version 2.1.0\n"
      "Experiment unit\n"
      "2 experiment properties\n"
      "map size INTEGER = 32\n"
      "robot TEXT = disc\n"
      "Running on testhost\n"
      "Starting at 2026-01-02 03:04:05\n"
      "<<<|\n"
      "no newline at the end\n"
      "|>>>\n"
      "<<<|\n"
      "|>>>\n"
      "7 is the random seed\n"
      "1.5 seconds per run\n"
      "512 MB per run\n"
      "2 runs per planner\n"
      "12.25 seconds spent to collect the data\n"
      "1 enum type\n"
      "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|Exact solution|Crash|Unknown status|Unknown status\n"
      "2 planners\n"
      "toy_Walk\n"
      "2 common properties\n"
      "bias = 1\n"
      "range = 0.5\n"
      "4 properties for each run\n"
      "path length REAL\n"
      "solved BOOLEAN\n"
      "status ENUM\n"
      "time REAL\n"
      "2 runs\n"
      "3.5; 1; 6; 0.25; \n"
      "; 0; 4; 1.5; \n"
      "2 progress properties for each run\n"
      "best cost REAL\n"
      "time REAL\n"
      "2 runs\n"
      "4,0.1,;3.5,0.2,;\n"
      "\n"
      ".\n"
      "toy_Other\n"
      "0 common properties\n"
      "2 properties for each run\n"
      "nodes INTEGER\n"
      "time REAL\n"
      "1 runs\n"
      "10; 0.125; \n"
      ".\n";
   EXPECT_EQ( log.to_string(), expected );

   // Clean: no diagnostic at all, and the same text from write().
   const auto report = benchlog::validate_string( expected, "layout" );
   EXPECT_TRUE( report.diagnostics.empty() ) << benchlog::format_text( report.diagnostics.front() );
   std::ostringstream out;
   log.write( out );
   EXPECT_EQ( out.str(), expected );
}

TEST( log_writer, defaults )
{
   log_writer log( "defaults" );
   log.add_planner( "p" ).add_run( { { "time", 0.5 } } );
   const std::string text = log.to_string();
   EXPECT_EQ( text.rfind( "UNKNOWN version 0.0.0\nExperiment defaults\n0 experiment properties\nRunning on ", 0 ), 0u ) << text;
   const auto report = benchlog::validate_string( text, "defaults" );
   EXPECT_EQ( report.errors, 0u );
   EXPECT_EQ( report.warnings, 0u );
   EXPECT_NE( text.find( "\n0 is the random seed\n0 seconds per run\n0 MB per run\n1 runs per planner\n" ), std::string::npos ) << text;
   // The date is local time "%F %T".
   const std::size_t at = text.find( "Starting at " );
   ASSERT_NE( at, std::string::npos );
   const std::string date = text.substr( at + 12, text.find( '\n', at ) - at - 12 );
   ASSERT_EQ( date.size(), 19u ) << date;
   EXPECT_EQ( date[ 4 ], '-' );
   EXPECT_EQ( date[ 10 ], ' ' );
   EXPECT_EQ( date[ 13 ], ':' );
}

TEST( log_writer, real_formatting )
{
   log_writer log = fixed_header();
   auto p = log.add_planner( "p" );
   p.add_run( { { "a", 0.1 + 0.2 }, { "b", 1234567.0 }, { "c", 0.000281312 }, { "d", std::numeric_limits< double >::infinity() } } );
   p.add_run( { { "a", -std::numeric_limits< double >::quiet_NaN() }, { "b", 1e-7 }, { "c", -2.5f }, { "d", -std::numeric_limits< double >::infinity() } } );
   const std::string ompl = log.to_string();
   EXPECT_NE( ompl.find( "\n0.3; 1.23457e+06; 0.000281312; inf; \nnan; 1e-07; -2.5; -inf; \n" ), std::string::npos ) << ompl;

   log.set_real_format( benchlog::real_format::shortest );
   const std::string exact = log.to_string();
   EXPECT_NE( exact.find( "\n0.30000000000000004; 1234567; 0.000281312; inf; \n" ), std::string::npos ) << exact;
   EXPECT_NE( exact.find( "\n1.5 seconds per run\n" ), std::string::npos );
}

// A comma locale must not leak into the log (OMPL 1.2 to 1.4.1 wrote "0,5").
struct comma_decimal : std::numpunct< char > {
   char do_decimal_point() const override { return ','; }
   char do_thousands_sep() const override { return '.'; }
   std::string do_grouping() const override { return "\3"; }
};

TEST( log_writer, locale_independent )
{
   // The C library's locale if one with a comma is installed, and C++'s always.
   for( const char* name : { "de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8" } ) {
      if( std::setlocale( LC_ALL, name ) != nullptr ) {
         break;
      }
   }
   const std::locale before = std::locale::global( std::locale( std::locale::classic(), new comma_decimal ) );
   log_writer log = fixed_header();
   log.add_planner( "p", { { "range", 0.5 } } ).add_run( { { "time", 0.25 }, { "n", 1234567 } } );
   const std::string text = log.to_string();
   std::locale::global( before );
   std::setlocale( LC_ALL, "C" );
   EXPECT_NE( text.find( "range = 0.5\n" ), std::string::npos ) << text;
   EXPECT_NE( text.find( "\n1234567; 0.25; \n" ), std::string::npos ) << text;
   EXPECT_NE( text.find( "\n1.5 seconds per run\n" ), std::string::npos ) << text;
}

TEST( log_writer, types )
{
   log_writer log = fixed_header();
   auto p = log.add_planner( "p" );
   // An INTEGER written by a value widens to REAL when a REAL value comes.
   p.add_run( { { "cost", 3 } } );
   p.add_run( { { "cost", 2.5 } } );
   // An integer fits a REAL and an ENUM.
   p.add_run( { { "cost", 4 } } ).set_status( planner_status::crash );
   p.run( 0 ).set( "status", 1 );
   // Explicit types, OMPL style: the text is checked and kept.
   p.add_run( { { "time REAL", "1.25" }, { "flag BOOLEAN", "true" }, { "count INTEGER", "-3" }, { "label TEXT", "a, b" } } );
   const std::string text = log.to_string();
   EXPECT_NE( text.find( "\n6 properties for each run\ncost REAL\ncount INTEGER\nflag BOOLEAN\nlabel TEXT\nstatus ENUM\ntime REAL\n4 runs\n3; ; ; ; 1; ; \n2.5; ; ; ; ; ; \n4; ; ; ; 7; ; \n; -3; 1; a, b; ; 1.25; \n" ), std::string::npos ) << text;
   EXPECT_EQ( benchlog::validate_string( text, "types" ).warnings, 0u );
   EXPECT_STREQ( benchlog::type_word( property_type::enumeration ), "ENUM" );
   EXPECT_EQ( benchlog::planner_status_descriptions().size(), 10u );
}

TEST( log_writer, enums )
{
   log_writer log = fixed_header();
   log.set_enum( "phase", { "warm up", "search", "refine" } );
   auto p = log.add_planner( "p" );
   p.add_run( { { "phase", benchlog::property_value::enum_index( 2 ) } } );
   const std::string text = log.to_string();
   EXPECT_NE( text.find( "\n2 enum types\nstatus|Unknown status|" ), std::string::npos ) << text;
   EXPECT_NE( text.find( "|Unknown status\nphase|warm up|search|refine\n1 planners\n" ), std::string::npos ) << text;

   p.add_run( { { "phase", benchlog::property_value::enum_index( 3 ) } } );
   EXPECT_THROW( log.to_string(), std::invalid_argument );   // outside its enum

   log_writer undeclared = fixed_header();
   undeclared.add_planner( "p" ).add_run( { { "mode", benchlog::property_value::enum_index( 0 ) } } );
   EXPECT_THROW( undeclared.to_string(), std::invalid_argument );

   // Replacing the status enum, e.g. with OMPL 1.5's nine descriptions.
   log_writer nine = fixed_header();
   std::vector< std::string > descriptions = benchlog::planner_status_descriptions();
   descriptions.pop_back();
   nine.set_enum( "status", descriptions ).add_planner( "p" ).add_run().set_status( planner_status::abort );
   EXPECT_NE( nine.to_string().find( "\n1 enum type\nstatus|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|Exact solution|Crash|Unknown status\n" ), std::string::npos );
   nine.add_planner( "q" ).add_run().set_status( planner_status::infeasible );
   EXPECT_THROW( nine.to_string(), std::invalid_argument );
}

TEST( log_writer, progress )
{
   log_writer log = fixed_header();
   auto p = log.add_planner( "p" );
   p.declare_progress_property( "best cost", property_type::real );
   auto run = p.add_run( { { "time", 1.0 } } );
   run.add_progress( 0.5, { { "best cost", 2.0 }, { "iterations", 10 } } );
   run.add_progress( 0.5000001, { { "iterations", 20 } } );   // formats like 0.5 with 6 digits
   EXPECT_THROW( run.add_progress( 0.4 ), std::invalid_argument );
   EXPECT_THROW( run.add_progress( 0.6, { { "time", 0.6 } } ), std::invalid_argument );
   EXPECT_THROW( run.add_progress( 0.7, { { "note", "text" } } ), std::invalid_argument );
   EXPECT_THROW( run.add_progress( std::nan( "" ) ), std::invalid_argument );
   p.add_run( { { "time", 2.0 } } );
   const std::string text = log.to_string();
   EXPECT_NE( text.find( "\n3 progress properties for each run\nbest cost REAL\niterations INTEGER\ntime REAL\n2 runs\n2,10,0.5,;,20,0.5000001,;\n\n.\n" ), std::string::npos ) << text;
   const auto report = benchlog::validate_string( text, "progress" );
   EXPECT_EQ( report.warnings, 0u );

   // A planner that declared progress but never sampled still has the section.
   log_writer quiet = fixed_header();
   auto q = quiet.add_planner( "q" );
   q.declare_progress_property( "best cost", property_type::real );
   q.add_run( { { "time", 1.0 } } );
   EXPECT_NE( quiet.to_string().find( "\n2 progress properties for each run\nbest cost REAL\ntime REAL\n1 runs\n\n.\n" ), std::string::npos );
}

TEST( log_writer, rejects_what_would_break_the_log )
{
   using IA = std::invalid_argument;
   EXPECT_THROW( log_writer( "" ), IA );
   EXPECT_THROW( log_writer( "two\nlines" ), IA );
   EXPECT_THROW( log_writer( " padded" ), IA );
   log_writer log = fixed_header();
   EXPECT_THROW( log.set_library( "my lib", "1" ), IA );
   EXPECT_THROW( log.set_library( "lib", "1 beta" ), IA );
   EXPECT_THROW( log.set_host( "a host" ), IA );
   EXPECT_THROW( log.set_date( "" ), IA );
   EXPECT_THROW( log.set_setup( "text\n|>>>\nmore" ), IA );
   EXPECT_THROW( log.set_cpuinfo( "crlf\r\n" ), IA );
   EXPECT_THROW( log.set_property( "name", "x" ), IA );              // a fixed column of experiments
   EXPECT_THROW( log.set_property( "x y", "a = b" ), IA );           // the reference splits on " = "
   EXPECT_THROW( log.set_property( "empty", "" ), IA );
   EXPECT_THROW( log.set_property( "Running on x", 1 ), IA );
   EXPECT_THROW( log.set_enum( "status", { "a|b" } ), IA );
   EXPECT_THROW( log.set_enum( "phase", {} ), IA );
   EXPECT_THROW( log.set_enum( "phase", { "" } ), IA );
   EXPECT_THROW( log.set_enum( "phase", { "two planners" } ), IA );  // would read as "<n> planners"
   EXPECT_THROW( log.set_time_limit( std::nan( "" ) ), IA );
   EXPECT_THROW( log.add_planner( "" ), IA );
   EXPECT_THROW( log.add_planner( "." ), IA );
   EXPECT_THROW( log.add_planner( "p\n" ), IA );
   EXPECT_THROW( log.add_planner( "p", { { "a = b", 1 } } ), IA );
   {
      // Two planners of one name would be pooled by every reader (E218).
      log_writer twice = fixed_header();
      twice.add_planner( "geometric_RRT", { { "range", 0.1 } } );
      EXPECT_THROW( twice.add_planner( "geometric_RRT", { { "range", 0.2 } } ), IA );
      EXPECT_EQ( twice.planner_count(), 1u );
   }
   EXPECT_THROW( log.add_planner( "p", { { "a", "multi\nline" } } ), IA );

   auto p = log.add_planner( "p" );
   auto run = p.add_run();
   EXPECT_THROW( run.set( "", 1 ), IA );
   EXPECT_THROW( run.set( "order", 1 ), IA );          // an SQL keyword
   EXPECT_THROW( run.set( "2d motions", 1 ), IA );     // starts with a digit
   EXPECT_THROW( run.set( "a.b", 1 ), IA );
   EXPECT_THROW( run.set( "a  b", 1 ), IA );
   EXPECT_THROW( run.set( "id", 1 ), IA );             // a fixed column of runs
   EXPECT_THROW( run.set( "label", "a; b" ), IA );
   EXPECT_THROW( run.set( "label", "a\nb" ), IA );
   EXPECT_THROW( run.set( "time REAL", "0,5" ), IA );  // a decimal comma
   EXPECT_THROW( run.set( "time REAL", "fast" ), IA );
   EXPECT_THROW( run.set( "n INTEGER", 1.5 ), IA );
   EXPECT_THROW( run.set( "ok BOOLEAN", 2 ), IA );
   run.set( "best cost", 1.0 );
   EXPECT_THROW( run.set( "best_cost", 1.0 ), IA );    // the same database column
   EXPECT_THROW( run.set( "Best Cost", 1.0 ), IA );    // column names ignore case
   EXPECT_THROW( run.set( "best cost", true ), IA );   // REAL, then BOOLEAN
   EXPECT_THROW( run.set( "best cost", "low" ), IA );
   run.set( "solved", true );
   EXPECT_THROW( p.add_run( { { "solved", 1.0 } } ), IA );
   EXPECT_THROW( p.run( 99 ), std::out_of_range );
   // After all that, what was accepted is still a clean log.
   EXPECT_EQ( benchlog::validate_string( log.to_string(), "after" ).warnings, 0u );
}

TEST( log_writer, write_file_is_atomic )
{
   const benchlog::test::temp_dir dir;
   const fs::path target = dir / "atomic.log";
   std::ofstream( target ) << "old content\n";
   log_writer log = fixed_header();
   log.add_planner( "p" ).add_run( { { "time", 0.5 } } );
   log.write_file( target.string() );
   EXPECT_EQ( slurp( target ), log.to_string() );
   for( const auto& e : fs::directory_iterator( target.parent_path() ) ) {
      EXPECT_EQ( e.path().filename().string().find( ".tmp-" ), std::string::npos ) << e.path();
   }
   EXPECT_THROW( log.write_file( ( target.parent_path() / "no" / "such" / "dir.log" ).string() ), std::runtime_error );

   // An invalid log is never written, not even partly.
   const fs::path untouched = dir / "untouched.log";
   fs::remove( untouched );
   log.add_planner( "q" ).add_run( { { "mode", benchlog::property_value::enum_index( 0 ) } } );
   EXPECT_THROW( log.write_file( untouched.string() ), std::invalid_argument );
   EXPECT_FALSE( fs::exists( untouched ) );
}

// A log that OMPL wrote, replayed through the API, comes out byte for byte.
std::string replay( const benchlog::document& doc )
{
   const auto& pre = doc.pre;
   log_writer log( pre.experiment.value );
   log.set_library( pre.library->value, pre.version ? pre.version->value : "" );
   for( const auto& p : pre.experiment_properties ) {
      log.set_property( p.name + " " + p.type, p.value );
   }
   log.set_host( pre.hostname.value ).set_date( pre.date.value ).set_setup( pre.setup->text ).set_cpuinfo( pre.cpuinfo->text );
   log.set_seed( *benchlog::parse_uint64( pre.seed->value ) )
      .set_time_limit( *benchlog::parse_double( pre.time_limit.value ) )
      .set_memory_limit( *benchlog::parse_double( pre.memory_limit->value ) )
      .set_run_count( *benchlog::parse_uint64( pre.run_count->value ) )
      .set_total_time( *benchlog::parse_double( pre.total_time.value ) );
   for( const auto& e : pre.enums ) {
      log.set_enum( e.name, e.values );
   }
   for( const auto& p : doc.planners ) {
      auto planner = log.add_planner( p.header.name.value );
      for( const auto& c : p.header.common ) {
         planner.set_parameter( c.name, c.value );
      }
      std::size_t time_column = 0;
      if( p.progress ) {
         for( std::size_t k = 0; k < p.progress->header.properties.size(); ++k ) {
            const auto& d = p.progress->header.properties[ k ];
            if( d.name == "time" ) {
               time_column = k;
            }
            else {
               planner.declare_progress_property( d.name + " " + d.type );
            }
         }
      }
      for( std::size_t r = 0; r < p.runs.size(); ++r ) {
         auto run = planner.add_run();
         for( std::size_t k = 0; k < p.runs[ r ].values.size(); ++k ) {
            const auto& d = p.header.properties[ k ];
            run.set( d.name + " " + d.type, p.runs[ r ].values[ k ] );
         }
         if( !p.progress ) {
            continue;
         }
         for( const auto& sample : p.progress->runs.at( r ).samples ) {
            benchlog::property_vector values;
            for( std::size_t k = 0; k < sample.size(); ++k ) {
               const auto& d = p.progress->header.properties[ k ];
               if( k != time_column ) {
                  values.emplace_back( d.name + " " + d.type, sample[ k ] );
               }
            }
            run.add_progress( *benchlog::parse_double( sample[ time_column ] ), values );
         }
      }
   }
   return log.to_string();
}

// The version written: empty (1.5.0 to 1.5.2) or 1.4.2 and later, whose layout
// and number formatting the writer follows.
bool at_least_1_4_2( const std::string& version )
{
   if( version.empty() ) {
      return true;
   }
   int major = 0, minor = 0, patch = 0;
   if( std::sscanf( version.c_str(), "%d.%d.%d", &major, &minor, &patch ) < 2 ) {
      return false;
   }
   return std::make_tuple( major, minor, patch ) >= std::make_tuple( 1, 4, 2 );
}

TEST( log_writer, reproduces_ompl_logs )
{
   if( !benchlog::test::have_shared_corpus() ) {
      GTEST_SKIP() << "shared corpus not available";
   }
   std::vector< fs::path > logs = benchlog::test::files_in( benchlog::test::shared_dir() / "corpus" / "public", ".log" );
   for( const auto& l : benchlog::test::files_in( benchlog::test::shared_dir() / "corpus" / "dialects", ".log" ) ) {
      logs.push_back( l );
   }
   for( const auto& l : benchlog::test::files_in( benchlog::test::fixtures_dir() / "valid", ".log" ) ) {
      logs.push_back( l );
   }
   std::size_t reproduced = 0;
   for( const auto& path : logs ) {
      const auto read = benchlog::read_file( path.string() );
      // Only logs as OMPL 1.4.2 and later write them: a version line, both
      // blocks, no warnings but the empty version and names with spaces.
      const std::string original = slurp( path );
      bool as_written = read.parsed && read.doc.detected == benchlog::dialect::ompl && read.doc.pre.library && read.doc.pre.setup && read.doc.pre.cpuinfo && read.doc.pre.run_count && read.doc.pre.experiment_property_count && at_least_1_4_2( read.doc.pre.version ? read.doc.pre.version->value : "" ) && original.size() > 3 && original.compare( original.size() - 3, 3, "\n.\n" ) == 0;
      for( const auto& d : read.report.diagnostics ) {
         const auto c = benchlog::code_text( d.id );
         as_written = as_written && ( c == "W410" || c == "W405" );
      }
      if( !as_written ) {
         continue;
      }
      SCOPED_TRACE( path.filename().string() );
      ++reproduced;
      const std::string written = replay( read.doc );
      if( written != original ) {
         std::size_t k = 0;
         while( k < written.size() && k < original.size() && written[ k ] == original[ k ] ) {
            ++k;
         }
         ADD_FAILURE() << "first difference at byte " << k << ":\nwritten:  " << written.substr( k > 40 ? k - 40 : 0, 120 ) << "\noriginal: " << original.substr( k > 40 ? k - 40 : 0, 120 );
      }
   }
   RecordProperty( "reproduced", int( reproduced ) );
   EXPECT_GE( reproduced, 10u );
}

// ompl_benchmark_statistics (Debian's OMPL 1.5.2) reads what the writer writes.
TEST( log_writer, read_by_the_reference_script )
{
   const char* script = "/usr/bin/ompl_benchmark_statistics";
   if( !fs::exists( script ) ) {
      GTEST_SKIP() << "no ompl_benchmark_statistics";
   }
   log_writer log = fixed_header();
   log.set_property( "map size", 32 ).set_property( "robot", "disc" );
   auto p = log.add_planner( "toy_Walk", { { "range", 0.5 } } );
   p.add_run( { { "time", 0.25 }, { "solved", true }, { "solution length", 3.5 } } ).set_status( planner_status::exact_solution ).add_progress( 0.1, { { "best cost", 4.0 } } );
   p.add_run( { { "time", 1.5 }, { "solved", false } } ).set_status( planner_status::timeout );
   const benchlog::test::temp_dir dir;
   const fs::path file = dir / "reference.log";
   const fs::path db = dir / "reference.db";
   log.write_file( file.string() );
   const auto reference = benchlog::test::run( { script, file.string(), "-d", db.string() } );
   EXPECT_EQ( reference.status, 0 ) << reference.out << reference.err;
   sqlite3* handle = nullptr;
   ASSERT_EQ( sqlite3_open_v2( db.string().c_str(), &handle, SQLITE_OPEN_READONLY, nullptr ), SQLITE_OK );
   const auto count = [ & ]( const char* sql ) {
      sqlite3_stmt* statement = nullptr;
      sqlite3_prepare_v2( handle, sql, -1, &statement, nullptr );
      const int n = sqlite3_step( statement ) == SQLITE_ROW ? sqlite3_column_int( statement, 0 ) : -1;
      sqlite3_finalize( statement );
      return n;
   };
   EXPECT_EQ( count( "SELECT COUNT(*) FROM experiments WHERE mapsize = 32 AND robot = 'disc'" ), 1 );
   EXPECT_EQ( count( "SELECT COUNT(*) FROM runs WHERE solution_length IS NULL AND solved = 0 AND status = 4" ), 1 );
   EXPECT_EQ( count( "SELECT COUNT(*) FROM runs" ), 2 );
   EXPECT_EQ( count( "SELECT COUNT(*) FROM progress WHERE best_cost = 4" ), 1 );
   EXPECT_EQ( count( "SELECT COUNT(*) FROM enums WHERE name = 'status'" ), 10 );
   sqlite3_close( handle );
}

}  // namespace
