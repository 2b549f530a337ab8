// One error type (benchlog::error, benchlog/error.hpp) and one mapping of its kinds to
// exit codes (cli::run, tools/benchlog/command.cpp): every library's exception is a
// benchlog::error of the kind its failure is, and a command that lets one propagate
// exits with the code of spec/errors.md ("Exit codes") and says why.
#include <gtest/gtest.h>

#include <sstream>

#include "benchlog/ascii.hpp"
#include "benchlog/backends.hpp"
#include "benchlog/compare.hpp"
#include "benchlog/error.hpp"
#include "benchlog/migrate.hpp"
#include "benchlog/report.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/storage.hpp"
#include "command.hpp"

namespace {

using kind = benchlog::error::kind;
namespace cli = benchlog::cli;

// A command that throws what its first argument names, as a library would.
int run_throwing( const std::vector< std::string >& args, std::ostream&, std::ostream& )
{
   const std::string what = args.empty() ? "" : args.front();
   if( what == "invalid" ) {
      throw benchlog::report::report_error( kind::invalid, "db: not an SQLite database" );
   }
   if( what == "usage" ) {
      throw benchlog::compare::compare_error( kind::usage, "--alpha must be between 0 and 1" );
   }
   if( what == "io" ) {
      throw benchlog::sqlite::error( "db: disk I/O error", 10 );
   }
   if( what == "migrate" ) {
      throw benchlog::migrate::error( benchlog::migrate::error::reason::newer_layout, "db: written by a newer benchlog" );
   }
   if( what == "postgres" ) {
      throw benchlog::storage::postgres_unavailable( "postgresql://u:secret@host/db" );
   }
   if( what == "diagnostic" ) {
      throw benchlog::compare::compare_error( kind::invalid, "a.log:1:1: error: empty log [E002]\n\n^\na.log: cannot be read as a benchmark log" );
   }
   return 0;
}
BENCHLOG_COMMAND( "zz-throwing", "test only: throws a library error", run_throwing );

struct outcome {
   int status = -1;
   std::string err;
};

outcome run( const std::string& what )
{
   std::ostringstream out;
   std::ostringstream err;
   outcome o;
   o.status = cli::run( { "zz-throwing", what }, out, err );
   o.err = err.str();
   EXPECT_EQ( out.str(), "" );
   return o;
}

TEST( error_kinds, every_library_error_is_a_benchlog_error_of_its_kind )
{
   EXPECT_EQ( benchlog::storage::database_error( "x" ).error_kind(), kind::io );
   EXPECT_EQ( benchlog::storage::database_error( "x", false ).error_kind(), kind::io );
   EXPECT_EQ( benchlog::sqlite::error( "x", 11 ).error_kind(), kind::io );
   EXPECT_EQ( benchlog::storage::postgres_unavailable( "pg:" ).error_kind(), kind::usage );
   namespace m = benchlog::migrate;
   EXPECT_EQ( m::error( m::error::reason::io, "x" ).error_kind(), kind::io );
   for( const auto r : { m::error::reason::not_a_database, m::error::reason::unknown_layout, m::error::reason::newer_layout } ) {
      const m::error e( r, "x" );
      EXPECT_EQ( e.error_kind(), kind::invalid );
      EXPECT_EQ( e.error_reason(), r );
   }
   EXPECT_EQ( benchlog::report::report_error( kind::usage, "x" ).error_kind(), kind::usage );
   EXPECT_EQ( benchlog::compare::compare_error( kind::io, "x" ).error_kind(), kind::io );
   try {
      throw benchlog::migrate::error( m::error::reason::io, "the message" );
   }
   catch( const benchlog::error& e ) {
      EXPECT_STREQ( e.what(), "the message" );
   }
}

TEST( error_kinds, one_mapping_to_exit_codes )
{
   EXPECT_EQ( cli::exit_code_for( kind::invalid ), 1 );
   EXPECT_EQ( cli::exit_code_for( kind::usage ), 2 );
   EXPECT_EQ( cli::exit_code_for( kind::io ), 3 );
   EXPECT_EQ( cli::exit_code_for( cli::failure::usage ), 2 );
   for( const auto f : { cli::failure::missing, cli::failure::unreadable, cli::failure::directory, cli::failure::io } ) {
      EXPECT_EQ( cli::kind_of( f ), kind::io );
      EXPECT_EQ( cli::exit_code_for( f ), 3 );
   }
   for( const auto f : { cli::failure::not_a_log, cli::failure::not_a_database, cli::failure::binary, cli::failure::invalid } ) {
      EXPECT_EQ( cli::kind_of( f ), kind::invalid );
      EXPECT_EQ( cli::exit_code_for( f ), 1 );
   }
}

TEST( error_kinds, a_command_lets_library_errors_propagate_to_run )
{
   EXPECT_EQ( run( "ok" ).status, 0 );
   const outcome invalid = run( "invalid" );
   EXPECT_EQ( invalid.status, 1 );
   EXPECT_EQ( invalid.err, "benchlog zz-throwing: error: db: not an SQLite database\n" );
   const outcome usage = run( "usage" );
   EXPECT_EQ( usage.status, 2 );
   EXPECT_EQ( usage.err, "benchlog zz-throwing: error: --alpha must be between 0 and 1\n" );
   const outcome io = run( "io" );
   EXPECT_EQ( io.status, 3 );
   EXPECT_EQ( io.err, "benchlog zz-throwing: error: db: disk I/O error\n" );
   EXPECT_EQ( run( "migrate" ).status, 1 );
   const outcome postgres = run( "postgres" );
   EXPECT_EQ( postgres.status, 2 );
   EXPECT_EQ( postgres.err.find( "secret" ), std::string::npos ) << postgres.err;
   // A diagnostic before the message's last line is printed as it is.
   const outcome diagnostic = run( "diagnostic" );
   EXPECT_EQ( diagnostic.status, 1 );
   EXPECT_EQ( diagnostic.err, "a.log:1:1: error: empty log [E002]\n\n^\nbenchlog zz-throwing: error: a.log: cannot be read as a benchmark log\n" );
}

TEST( error_kinds, target_error_adds_the_target_and_keeps_the_kind )
{
   const benchlog::error e = cli::target_error( "postgresql://u:secret@host/db", benchlog::storage::database_error( "connection refused" ) );
   EXPECT_EQ( e.error_kind(), kind::io );
   EXPECT_NE( std::string( e.what() ).find( "connection refused" ), std::string::npos );
   EXPECT_EQ( std::string( e.what() ).find( "secret" ), std::string::npos ) << e.what();
   const benchlog::error u = cli::target_error( "pg:", benchlog::storage::postgres_unavailable( "pg:" ) );
   EXPECT_EQ( u.error_kind(), kind::usage );
   EXPECT_STREQ( u.what(), benchlog::storage::postgres_unavailable( "pg:" ).what() );
}

TEST( ascii, iequals_folds_ascii_letters_only )
{
   EXPECT_TRUE( benchlog::iequals( "plannerConfigs", "PLANNERCONFIGS" ) );
   EXPECT_TRUE( benchlog::iequals( "", "" ) );
   EXPECT_FALSE( benchlog::iequals( "time", "times" ) );
   EXPECT_FALSE( benchlog::iequals( "a_b", "a-b" ) );
   EXPECT_FALSE( benchlog::iequals( "[", "{" ) );   // 0x5B and 0x7B differ by 32 but are not letters
   EXPECT_FALSE( benchlog::iequals( "\xc9", "\xe9" ) );   // Latin-1 É/é: not folded, whatever the locale
}

}  // namespace
