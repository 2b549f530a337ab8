// sqlite::document_reader (benchlog/sqlite_reader.hpp) and log_events_writer
// (benchlog/writer.hpp): the streaming pieces of `export`. Its outputs against
// main's are checked byte for byte by export_identical.sh.
#include <gtest/gtest.h>

#include <sstream>

#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/sqlite_reader.hpp"
#include "benchlog/writer.hpp"
#include "support.hpp"

namespace benchlog::test {
namespace {

std::string events_log( const document& doc )
{
   std::ostringstream out;
   log_events_writer w( out );
   replay( doc, w );
   return out.str();
}

// The events give write_log's text for every log with LF line ends.
TEST( log_events_writer, writes_what_write_log_writes )
{
   std::vector< fs::path > logs = files_in( fixtures_dir() / "valid", ".log" );
   for( const auto& p : files_in( shared_dir() / "corpus" / "public", ".log" ) ) {
      logs.push_back( p );
   }
   std::size_t compared = 0;
   for( const auto& log : logs ) {
      const read_result read = benchlog::read_file( log.string() );
      if( !read.parsed || read.doc.lines.crlf || read.doc.lines.cr ) {
         continue;
      }
      SCOPED_TRACE( log.string() );
      EXPECT_EQ( events_log( read.doc ), to_log_string( read.doc ) );
      ++compared;
   }
   EXPECT_GT( compared, 20u );
}

// A database made from the SQL dump of a fixture.
fs::path fixture_database( const temp_dir& dir, const std::string& dump )
{
   const fs::path db = dir.path() / ( dump + ".db" );
   sqlite::connection c( db.string() );
   c.execute( read_file( fixtures_dir() / "db" / ( dump + ".sql" ) ) );
   return db;
}

TEST( document_reader, documents_and_events_agree )
{
   const temp_dir dir;
   const fs::path db = fixture_database( dir, "ompl-1.x" );
   const sqlite::document_reader reader( db.string() );
   ASSERT_FALSE( reader.experiments().empty() );
   std::size_t seen = 0;
   sqlite::read_documents( db.string(), {}, [ & ]( const sqlite::experiment_entry& e, document&& doc ) {
      ASSERT_LT( seen, reader.experiments().size() );
      EXPECT_EQ( e.id, reader.experiments()[ seen ].id );
      EXPECT_EQ( doc.pre.experiment.value, e.name );
      std::ostringstream streamed;
      log_events_writer w( streamed );
      reader.read( seen, w );
      EXPECT_EQ( streamed.str(), to_log_string( doc ) );
      // The log reads back into the same document.
      const read_result back = benchlog::read_string( streamed.str(), e.name );
      ASSERT_TRUE( back.parsed );
      EXPECT_EQ( to_log_string( back.doc ), streamed.str() );
      ++seen;
   } );
   EXPECT_EQ( seen, reader.experiments().size() );

   sqlite::read_options only;
   only.experiment = reader.experiments().back().name;
   const sqlite::document_reader one( db.string(), only );
   ASSERT_FALSE( one.experiments().empty() );
   for( const auto& e : one.experiments() ) {
      EXPECT_EQ( e.name, only.experiment );
   }
   only.experiment = "no such experiment";
   EXPECT_TRUE( sqlite::document_reader( db.string(), only ).experiments().empty() );
}

// Every experiment's log, as export writes it.
std::vector< std::string > exported_logs( const fs::path& db )
{
   std::vector< std::string > out;
   const sqlite::document_reader reader( db.string() );
   for( std::size_t k = 0; k < reader.experiments().size(); ++k ) {
      std::ostringstream text;
      log_events_writer w( text );
      reader.read( k, w );
      out.push_back( text.str() );
   }
   return out;
}

// The planning pass cuts blocks from one id-ordered pass and reads a block's progress
// by its id range: runs of experiments interleaved by id, gaps between ids and progress
// rows of no run inside a range must not change what is read.
TEST( document_reader, interleaved_experiments_gaps_and_stray_progress )
{
   const temp_dir dir;
   const fs::path db = fixture_database( dir, "ompl-1.x" );
   const std::vector< std::string > before = exported_logs( db );
   ASSERT_GE( before.size(), 2u );
   {
      sqlite::open_options no_cascade;
      no_cascade.foreign_keys = false;
      sqlite::connection c( db.string(), no_cascade );
      c.execute( "CREATE TEMP TABLE renumbered AS SELECT id AS old, ( ROW_NUMBER() OVER ( PARTITION BY experimentid ORDER BY id ) ) * 10 + experimentid AS new FROM runs;"
                 "UPDATE progress SET runid = -( SELECT new FROM renumbered WHERE old = runid );"
                 "UPDATE runs SET id = -( SELECT new FROM renumbered WHERE old = id );"
                 "UPDATE progress SET runid = -runid;"
                 "UPDATE runs SET id = -id;"
                 "INSERT INTO progress ( runid, time ) SELECT min( id ) + 5, 0.5 FROM runs;"
                 "INSERT INTO progress ( runid, time ) SELECT max( id ) - 5, 0.5 FROM runs;" );
      ASSERT_GT( sqlite::query_int( c.get(), "SELECT count(*) FROM progress WHERE runid NOT IN ( SELECT id FROM runs )" ), 0 );
      ASSERT_GT( sqlite::query_int( c.get(), "SELECT count(*) FROM runs a JOIN runs b ON b.id = ( SELECT min( id ) FROM runs WHERE id > a.id ) WHERE a.experimentid <> b.experimentid" ), 0 );
   }
   EXPECT_EQ( exported_logs( db ), before );
}

TEST( document_reader, refuses_what_it_cannot_read )
{
   const temp_dir dir;
   try {
      sqlite::document_reader( ( dir.path() / "absent.db" ).string() );
      FAIL() << "no error";
   }
   catch( const storage::database_error& e ) {
      EXPECT_NE( std::string( e.what() ).find( "no such file" ), std::string::npos ) << e.what();
   }
   const fs::path db = fixture_database( dir, "ompl-1.x" );
   {
      sqlite::open_options no_cascade;   // the runs stay, their planner goes
      no_cascade.foreign_keys = false;
      sqlite::connection c( db.string(), no_cascade );
      c.execute( "DELETE FROM plannerConfigs WHERE id = (SELECT max(plannerid) FROM runs)" );
   }
   // Before a row is handed out: a writer never starts on it.
   try {
      sqlite::document_reader reader( db.string() );
      FAIL() << "no error";
   }
   catch( const storage::database_error& e ) {
      EXPECT_NE( std::string( e.what() ).find( "which plannerConfigs does not have" ), std::string::npos ) << e.what();
   }
}

// Rows come one at a time: a handler sees every run of a 20,000-run experiment,
// each with its block's columns.
class counting_handler : public handler {
public:
   void on_planner_begin( const planner_header& h ) override { columns = h.properties.size(); }
   void on_run( const run_view& row ) override
   {
      ++runs;
      wrong += row.cells->size() != columns;
   }
   std::size_t columns = 0;
   std::size_t runs = 0;
   std::size_t wrong = 0;
};

TEST( document_reader, streams_the_runs_of_a_big_experiment )
{
   const temp_dir dir;
   const fs::path db = fixture_database( dir, "ompl-1.x" );
   std::int64_t before = 0;
   {
      sqlite::connection c( db.string() );
      before = sqlite::query_int( c.get(), "SELECT count(*) FROM runs WHERE experimentid = (SELECT min(id) FROM experiments)" );
      ASSERT_GT( before, 0 );
      std::string columns;
      for( const auto& col : sqlite::table_columns( c.get(), "runs" ) ) {
         if( col.name != "id" ) {
            columns += ( columns.empty() ? "" : ", " ) + sqlite::quote( col.name );
         }
      }
      // Doubling the first experiment's runs until it has 20,000 or more.
      while( sqlite::query_int( c.get(), "SELECT count(*) FROM runs WHERE experimentid = (SELECT min(id) FROM experiments)" ) < 20000 ) {
         c.execute( "INSERT INTO runs (" + columns + ") SELECT " + columns + " FROM runs WHERE experimentid = (SELECT min(id) FROM experiments)" );
      }
   }
   sqlite::connection c( db.string(), sqlite::untrusted_read_only() );
   const auto expected = std::size_t( sqlite::query_int( c.get(), "SELECT count(*) FROM runs WHERE experimentid = (SELECT min(id) FROM experiments)" ) );
   const sqlite::document_reader reader( db.string() );
   counting_handler h;
   reader.read( 0, h );
   EXPECT_EQ( h.runs, expected );
   EXPECT_EQ( h.wrong, 0u );
   counting_handler headers;
   reader.read_headers( 0, headers );
   EXPECT_EQ( headers.runs, 0u );
}

}  // namespace
}  // namespace benchlog::test
