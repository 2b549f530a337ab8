// Databases that are hostile or unusual: markup in every text, text in numeric
// columns, NULLs, nan, empty experiments, planners without runs, missing tables
// and columns; errors and exit codes; the size of a 100,000-run report.
#include <chrono>

#include "report_support.hpp"

namespace benchlog::report::test {
namespace {

const std::string hostile = "<script>alert(\"x\")</script>&amp;'\"";

// A database with every awkward value the report must survive.
void build_hostile( const fs::path& path )
{
   connection db( path );
   db.exec( reference_schema );
   db.exec( "ALTER TABLE experiments ADD \"weird <param>\" TEXT;"
            "ALTER TABLE runs ADD time REAL; ALTER TABLE runs ADD solved BOOLEAN; ALTER TABLE runs ADD status ENUM;"
            "ALTER TABLE runs ADD memory REAL; ALTER TABLE runs ADD solution_length REAL; ALTER TABLE runs ADD \"<b>odd</b>\" REAL;"
            "ALTER TABLE runs ADD host VARCHAR(128); ALTER TABLE runs ADD correct BOOLEAN;"
            "ALTER TABLE progress ADD best_cost REAL;" );
   db.exec( "INSERT INTO experiments (id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup, \"weird <param>\") VALUES "
            "(1, '<script>alert(\"x\")</script>&amp;''\"', 1, 10, 1000, 4, 'OMPL <1.6>', '<host>', 'Model name: <cpu>', '2024', '1', '</pre><script>x</script>', '<v>'),"
            "(2, 'empty experiment', 0, 10, 1000, 0, 'OMPL 1.6.0', 'h', NULL, NULL, NULL, NULL, NULL),"
            "(3, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL);" );
   db.exec( "INSERT INTO plannerConfigs (id, name, settings) VALUES (1, 'geometric_<img src=x onerror=alert(1)>', 'a = <1>\n;'), (2, 'control_idle', ''), (3, 'geometric_RRT', NULL), (4, '=HYPERLINK(\"x\",\"y\"),1', '');" );
   db.exec( "INSERT INTO enums VALUES ('status', 9, '<i>hostile</i> status');" );
   // Text, NULL, nan, inf, words, the DBL_MAX stand-in, invalid UTF-8 and control bytes.
   db.exec( "INSERT INTO runs (experimentid, plannerid, time, solved, status, memory, solution_length, \"<b>odd</b>\", host, correct) VALUES "
            "(1, 1, 0.5, 'true', 6, 10, 1.5, 1, 'h1', 1),"
            "(1, 1, 'abc', 'false', 4, NULL, NULL, 2, 'h2', 0),"
            "(1, 1, '-nan', NULL, 9, 'inf', 1.79769e+308, 3, X'FF00FE', NULL),"
            "(1, 1, 0.25, 1, 42, 11, 1.25, NULL, char(1, 27, 65), 1),"
            "(1, 4, 0.7, 1, 6, 12, 2.0, 1, 'h', 1),"
            "(1, 3, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL),"
            "(3, 3, 1, 1, 6, 1, 1, 1, 'x', 1),"
            "(99, 1, 1, 1, 6, 1, 1, 1, 'orphan', 1);" );
   db.exec( "INSERT INTO progress VALUES (1, 0.1, 'inf'), (1, 0.2, 2.0), (1, 'text', 1.0), (4, 0.1, NULL), (4, 0.2, 1.5);" );
}

TEST( ReportRobustness, HostileTextIsEscapedAndOddValuesAreCounted )
{
   temp_dir tmp;
   const fs::path db = tmp / "hostile.db";
   build_hostile( db );
   const std::string html = report_string( db );
   expect_well_formed( html, tmp.path() );
   EXPECT_EQ( count( html, "<script" ), 0u );
   EXPECT_EQ( count( html, "<img" ), 0u );
   EXPECT_EQ( count( html, "<i>hostile" ), 0u );
   EXPECT_NE( html.find( "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;&amp;amp;&#39;&quot;" ), std::string::npos );
   EXPECT_NE( html.find( "&lt;img src=x onerror=alert(1)&gt;" ), std::string::npos ) << "prefix stripped, name escaped";
   EXPECT_NE( html.find( "&lt;i&gt;hostile&lt;/i&gt; status" ), std::string::npos ) << "enum descriptions are labels";
   EXPECT_NE( html.find( "value 42 (no description)" ), std::string::npos );
   EXPECT_NE( html.find( "This experiment has no runs." ), std::string::npos );
   EXPECT_NE( html.find( "Planners without runs in the database: idle" ), std::string::npos );
   EXPECT_NE( html.find( "1 runs refer to a missing experiment or planner" ), std::string::npos );
   EXPECT_NE( html.find( "(no name)" ), std::string::npos );

   const auto rows = summary_rows( html );
   const auto row = std::find_if( rows.begin(), rows.end(), [ & ]( const summary_row& r ) { return r.experiment == hostile && r.data.at( "planner" ) == "<img src=x onerror=alert(1)>"; } );
   ASSERT_NE( row, rows.end() );
   EXPECT_EQ( row->data.at( "runs" ), "4" );
   EXPECT_EQ( row->data.at( "solved" ), "2" ) << "'true' and 1 are solved; 'false' and NULL are not";
   EXPECT_EQ( row->data.at( "time-n" ), "2" ) << "'abc' and '-nan' are missing";
   EXPECT_EQ( row->data.at( "time-median" ), "0.375" );
   EXPECT_EQ( row->data.at( "length-n" ), "2" ) << "NULL and the DBL_MAX stand-in are missing";
   const auto rrt = std::find_if( rows.begin(), rows.end(), [ & ]( const summary_row& r ) { return r.data.at( "planner" ) == "RRT" && !r.experiment.empty(); } );
   ASSERT_NE( rrt, rows.end() );
   EXPECT_EQ( rrt->data.at( "time-n" ), "0" );
}

// The downloads of hostile names: file names of safe characters only, the SVG escaped like
// the page, the CSV quoted and safe from spreadsheet formulas.
TEST( ReportDownloads, HostileNamesStayEscapedInDataUrisFileNamesSvgAndCsv )
{
   temp_dir tmp;
   const fs::path db = tmp / "hostile.db";
   build_hostile( db );
   const std::string html = report_string( db );
   expect_well_formed( html, tmp.path() );  // also parses every SVG (XML) and CSV
   const auto links = downloads( html );
   ASSERT_GE( links.size(), 10u );
   std::size_t svgs = 0;
   std::size_t planner_rows = 0;
   std::size_t formula_rows = 0;
   for( const auto& d : links ) {
      EXPECT_TRUE( std::regex_match( d.name, std::regex( "[A-Za-z0-9_][A-Za-z0-9._-]*\\.(svg|csv)" ) ) ) << d.name;
      if( d.media_type == "image/svg+xml" ) {
         ++svgs;
         EXPECT_EQ( d.content.find( "<script" ), std::string::npos ) << d.name;
         EXPECT_EQ( d.content.find( "<img" ), std::string::npos ) << d.name;
         EXPECT_EQ( d.content.find( "<i>" ), std::string::npos ) << d.name;
         EXPECT_EQ( d.content.rfind( "<?xml version='1.0' encoding='UTF-8'?>\n<svg font-family='DejaVu Sans, Liberation Sans, Arial, sans-serif' font-size='12' xmlns='http://www.w3.org/2000/svg'", 0 ), 0u ) << d.content.substr( 0, 200 );
         EXPECT_NE( d.content.find( "<title>" ), std::string::npos );
      }
      else {
         EXPECT_EQ( d.media_type, "text/csv;charset=utf-8" );
         planner_rows += count( d.content, "\n<img src=x onerror=alert(1)>," );
         formula_rows += count( d.content, "\n\"'=HYPERLINK(\"\"x\"\",\"\"y\"\"),1\"," );
         EXPECT_EQ( count( d.content, "\n=" ), 0u ) << d.name << ": a cell that a spreadsheet runs";
      }
   }
   EXPECT_EQ( svgs * 2, links.size() );
   EXPECT_GT( planner_rows, 3u ) << "names are data in a CSV: written as they are, quoted where needed";
   EXPECT_GT( formula_rows, 3u ) << "a name that starts with = gets a leading '";
   const auto svg = std::find_if( links.begin(), links.end(), []( const download& d ) { return d.name.find( "-time-cdf.svg" ) != std::string::npos && d.name[ 0 ] == '_'; } );
   ASSERT_NE( svg, links.end() );
   EXPECT_EQ( svg->name, "_script_alert_x_script_amp_-time-cdf.svg" );
   EXPECT_NE( svg->content.find( "&lt;img src=x onerror=alert(1)&gt;" ), std::string::npos );
   EXPECT_NE( svg->content.find( "<title>&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;&amp;amp;&#39;&quot;: solved within time</title>" ), std::string::npos ) << svg->content.substr( 0, 600 );

   report_options plain;
   plain.downloads = false;
   EXPECT_TRUE( downloads( report_string( db, plain ) ).empty() );
}

// check_html.py accepts data: URIs only as a plot's downloads and still rejects the rest.
TEST( ReportDownloads, CheckHtmlAllowsDataUrisOnlyOnDownloadLinks )
{
   temp_dir tmp;
   const std::string svg = "data:image/svg+xml,%3Csvg%20xmlns='http://www.w3.org/2000/svg'%20font-family='x'%3E%3Ctitle%3Et%3C/title%3E%3C/svg%3E";
   const std::string csv = "data:text/csv;charset=utf-8,a,b%0A1,2%0A";
   const auto page = [ & ]( const std::string& body ) { return "<!DOCTYPE html>\n<html><head><title>t</title></head><body>" + body + "</body></html>\n"; };
   std::string output;
   const int ok = check_html( page( "<a download=\"a.svg\" href=\"" + svg + "\">SVG</a><a download=\"a.csv\" href=\"" + csv + "\">CSV</a>" ), tmp.path(), &output );
   if( ok == -1 ) {
      GTEST_SKIP() << "python3 not installed";
   }
   EXPECT_EQ( ok, 0 ) << output;
   const std::pair< const char*, std::string > rejected[] = {
      { "data: on <img>", "<img src=\"" + svg + "\"/>" },
      { "data: on <a> without download", "<a href=\"" + svg + "\">x</a>" },
      { "another media type", "<a download=\"a.html\" href=\"data:text/html,%3Cscript%3Ex%3C/script%3E\">x</a>" },
      { "a download name that does not fit", "<a download=\"a.html\" href=\"" + csv + "\">x</a>" },
      { "a path in the name", "<a download=\"../a.csv\" href=\"" + csv + "\">x</a>" },
      { "unencoded characters", "<a download=\"a.csv\" href=\"data:text/csv,a b\">x</a>" },
      { "an SVG with a script", "<a download=\"a.svg\" href=\"data:image/svg+xml,%3Csvg%20xmlns='http://www.w3.org/2000/svg'%20font-family='x'%3E%3Ctitle%3Et%3C/title%3E%3Cscript%3Ex%3C/script%3E%3C/svg%3E\">x</a>" },
      { "an SVG that does not parse", "<a download=\"a.svg\" href=\"data:image/svg+xml,%3Csvg%3E\">x</a>" },
      { "a ragged CSV", "<a download=\"a.csv\" href=\"data:text/csv,a,b%0A1%0A\">x</a>" },
      { "an external link", "<a download=\"a.csv\" href=\"https://example.org/a.csv\">x</a>" },
   };
   for( const auto& [ what, body ] : rejected ) {
      EXPECT_EQ( check_html( page( body ), tmp.path(), &output ), 1 ) << what << ": " << output;
   }
}

TEST( ReportRobustness, RobowflexSuccessColumnAndNoProgressTable )
{
   temp_dir tmp;
   const fs::path db = tmp / "robowflex.db";
   {
      connection c( db );
      c.exec( "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT, totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version TEXT, hostname TEXT, cpuinfo TEXT, date TEXT, seed TEXT, setup TEXT);"
              "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name TEXT NOT NULL, settings TEXT);"
              "CREATE TABLE enums (name TEXT, value INTEGER, description TEXT);"
              "CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, time REAL, success BOOLEAN, machine_hostname VARCHAR(128), waypoints INT);"
              "INSERT INTO experiments VALUES (1, 'pick', 2, 10, -1, -1, 'MoveIt! 1.1.0', 'h', NULL, '2021-Jul-14 10:11:12.1', '0', '');"
              "INSERT INTO plannerConfigs VALUES (1, 'RRTConnect', ''), (2, 'PRM', '');"
              "INSERT INTO runs VALUES (1, 1, 1, 0.1, 1, 'host1', 10), (2, 1, 1, 0.3, 0, 'host1', NULL), (3, 1, 2, 0.2, 1, 'host2', 12);" );
   }
   const std::string html = report_string( db );
   expect_well_formed( html, tmp.path() );
   EXPECT_NE( html.find( "Solved = the <code>success</code> column." ), std::string::npos );
   EXPECT_NE( html.find( "machine hostname (text)" ), std::string::npos );
   EXPECT_NE( html.find( "The database has no progress table." ), std::string::npos );
   const auto rows = summary_rows( html );
   ASSERT_EQ( rows.size(), 2u );
   EXPECT_EQ( rows[ 0 ].data.at( "planner" ), "RRTConnect" );
   EXPECT_EQ( rows[ 0 ].data.at( "solved" ), "1" );
   EXPECT_EQ( rows[ 0 ].data.at( "time-median" ), "0.20000000000000001" );
}

TEST( ReportRobustness, NoSolvedNoTimeNoRuns )
{
   temp_dir tmp;
   const fs::path db = tmp / "bare.db";
   {
      connection c( db );
      c.exec( "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT);"
              "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name TEXT NOT NULL);"
              "CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, cost REAL);"
              "CREATE TABLE progress (runid INTEGER, time REAL);"
              "INSERT INTO experiments VALUES (1, 'a'), (2, 'b');"
              "INSERT INTO plannerConfigs VALUES (1, 'X');"
              "INSERT INTO runs VALUES (1, 1, 1, 2.5), (2, 1, 1, NULL);" );
   }
   const std::string html = report_string( db );
   expect_well_formed( html, tmp.path() );
   EXPECT_NE( html.find( "no <code>solved</code> (or <code>success</code>) column" ), std::string::npos );
   EXPECT_NE( html.find( "no <code>time</code> column" ), std::string::npos );
   EXPECT_EQ( count( html, "<section class=\"experiment\"" ), 2u );

   // Empty database tables: a report that says so.
   const fs::path empty = tmp / "empty.db";
   {
      connection c( empty );
      c.exec( reference_schema );
   }
   const std::string none = report_string( empty );
   expect_well_formed( none, tmp.path() );
   EXPECT_NE( none.find( "The database holds no experiments." ), std::string::npos );
}

TEST( ReportRobustness, ExperimentAndAttributeSelection )
{
   temp_dir tmp;
   const fs::path db = tmp / "hostile.db";
   build_hostile( db );
   report_options options;
   options.experiments = { "empty experiment" };
   const std::string one = report_string( db, options );
   EXPECT_EQ( count( one, "<section class=\"experiment\"" ), 1u );
   EXPECT_NE( one.find( "data-experiment=\"empty experiment\"" ), std::string::npos );

   options = {};
   options.attributes = { "solution length", "best_cost" };
   const std::string some = report_string( db, options );
   EXPECT_NE( some.find( "data-attribute=\"solution_length\"" ), std::string::npos );
   EXPECT_EQ( some.find( "data-attribute=\"memory\"" ), std::string::npos );
   EXPECT_NE( some.find( "data-progress=\"best_cost\"" ), std::string::npos );

   options = {};
   options.experiments = { "nope" };
   try {
      report_string( db, options );
      FAIL() << "unknown experiment accepted";
   }
   catch( const report_error& e ) {
      EXPECT_EQ( e.error_kind(), report_error::kind::invalid );
      EXPECT_NE( std::string( e.what() ).find( "no experiment named 'nope'" ), std::string::npos ) << e.what();
   }
   options = {};
   options.attributes = { "nope" };
   EXPECT_THROW( report_string( db, options ), report_error );
}

report_error::kind error_kind_of( const fs::path& path )
{
   try {
      report_string( path );
   }
   catch( const report_error& e ) {
      EXPECT_FALSE( std::string( e.what() ).empty() );
      return e.error_kind();
   }
   ADD_FAILURE() << "no error for " << path;
   return report_error::kind::io;
}

TEST( ReportErrors, MissingNonDatabaseAndForeignSchema )
{
   temp_dir tmp;
   EXPECT_EQ( error_kind_of( tmp / "missing.db" ), report_error::kind::io );
   EXPECT_EQ( error_kind_of( tmp.path() ), report_error::kind::io );
   write_file( tmp / "text.db", "Experiment wall\nnot a database at all, just some text that is long enough\n" );
   EXPECT_EQ( error_kind_of( tmp / "text.db" ), report_error::kind::invalid );
   write_file( tmp / "zero.db", "" );
   EXPECT_EQ( error_kind_of( tmp / "zero.db" ), report_error::kind::invalid ) << "an empty file is an empty database: no tables";
   {
      connection c( tmp / "legacy.db" );
      c.exec( "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT); CREATE TABLE planner_RRT (runid INTEGER, time REAL);" );
   }
   EXPECT_EQ( error_kind_of( tmp / "legacy.db" ), report_error::kind::invalid );
   {
      connection c( tmp / "nocolumns.db" );
      c.exec( "CREATE TABLE experiments (id INTEGER); CREATE TABLE plannerConfigs (id INTEGER, name TEXT); CREATE TABLE runs (id INTEGER, plannerid INTEGER);" );
   }
   EXPECT_EQ( error_kind_of( tmp / "nocolumns.db" ), report_error::kind::invalid );
}

TEST( ReportErrors, DatabaseIsOpenedReadOnly )
{
   temp_dir tmp;
   const fs::path db = tmp / "ro.db";
   build_hostile( db );
   fs::permissions( db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read );
   const auto before = fs::last_write_time( db );
   EXPECT_NO_THROW( report_string( db ) );
   EXPECT_EQ( fs::last_write_time( db ), before );
   EXPECT_FALSE( fs::exists( tmp / "ro.db-journal" ) );
}

// Temporary files a report to `name` left beside it (.name.tmp-XXXXXX).
std::size_t leftovers( const fs::path& dir, const std::string& name )
{
   std::size_t n = 0;
   for( const auto& e : fs::directory_iterator( dir ) ) {
      const std::string f = e.path().filename().string();
      n += f != name && f.find( name ) != std::string::npos ? 1 : 0;
   }
   return n;
}

TEST( ReportCli, ExitCodesAndOutput )
{
   temp_dir tmp;
   const fs::path db = tmp / "hostile.db";
   build_hostile( db );
   const std::string exe = shell_quote( benchlog::test::benchlog_exe().string() );
   const fs::path html = tmp / "out.html";
   benchlog::test::process_result output;
   EXPECT_EQ( ( output = run_shell( exe + " report " + shell_quote( db.string() ) + " -o " + shell_quote( html.string() ) + " 2>&1" ) ).status, 0 ) << output.out;
   EXPECT_TRUE( fs::exists( html ) );
   EXPECT_EQ( leftovers( tmp.path(), "out.html" ), 0u );
   EXPECT_NE( output.out.find( "wrote" ), std::string::npos );
   // A report written over another keeps that file's mode (as the other outputs do).
   fs::permissions( html, fs::perms( 0604 ) );
   EXPECT_EQ( run_shell( "umask 077 && " + exe + " report " + shell_quote( db.string() ) + " -o " + shell_quote( html.string() ) + " >/dev/null 2>&1" ).status, 0 );
   EXPECT_EQ( unsigned( fs::status( html ).permissions() ) & 0777u, 0604u );

   EXPECT_EQ( ( output = run_shell( exe + " report " + shell_quote( db.string() ) + " -o - 2>/dev/null" ) ).status, 0 );
   EXPECT_EQ( output.out.rfind( "<!DOCTYPE html>", 0 ), 0u );

   EXPECT_EQ( ( output = run_shell( exe + " report --attribute memory " + shell_quote( db.string() ) + " --attribute time -o - 2>&1" ) ).status, 0 ) << output.out;
   EXPECT_NE( output.out.find( "data-attribute=\"memory\"" ), std::string::npos );
   EXPECT_NE( output.out.find( "data-attribute=\"time\"" ), std::string::npos );
   EXPECT_EQ( output.out.find( "data-attribute=\"solution_length\"" ), std::string::npos );

   EXPECT_EQ( ( output = run_shell( exe + " report " + shell_quote( ( tmp / "missing.db" ).string() ) + " -o - 2>&1" ) ).status, 3 ) << output.out;
   EXPECT_NE( output.out.find( "no such file" ), std::string::npos ) << output.out;
   write_file( tmp / "text.db", "this is not a database, it is a text file of some length\n" );
   EXPECT_EQ( ( output = run_shell( exe + " report " + shell_quote( ( tmp / "text.db" ).string() ) + " -o - 2>&1" ) ).status, 1 ) << output.out;
   // report takes logs too: a text file is read as one, and its first error shown.
   EXPECT_NE( output.out.find( "cannot be read as a benchmark log (nor is it an SQLite database)" ), std::string::npos ) << output.out;
   EXPECT_NE( output.out.find( "[E101]" ), std::string::npos ) << output.out;
   EXPECT_EQ( ( output = run_shell( exe + " report " + shell_quote( db.string() ) + " --experiment nope -o - 2>&1" ) ).status, 1 ) << output.out;
   EXPECT_EQ( ( output = run_shell( exe + " report 2>&1" ) ).status, 2 ) << output.out;
   EXPECT_EQ( ( output = run_shell( exe + " report --help 2>&1" ) ).status, 0 ) << output.out;
   EXPECT_EQ( ( output = run_shell( exe + " report " + shell_quote( db.string() ) + " -o " + shell_quote( db.string() ) + " 2>&1" ) ).status, 2 ) << output.out;
   EXPECT_NO_THROW( report_string( db ) ) << "the database is untouched";
   // A failed report leaves no file behind.
   const fs::path failed = tmp / "failed.html";
   EXPECT_EQ( run_shell( exe + " report " + shell_quote( ( tmp / "text.db" ).string() ) + " -o " + shell_quote( failed.string() ) + " 2>/dev/null" ).status, 1 );
   EXPECT_FALSE( fs::exists( failed ) );
   EXPECT_EQ( leftovers( tmp.path(), "failed.html" ), 0u );
}

// 100,000 runs with progress: the report summarises, so it stays small.
TEST( ReportScale, HundredThousandRunsGiveACompactReport )
{
   temp_dir tmp;
   const fs::path db = tmp / "large.db";
   {
      connection c( db );
      c.exec( reference_schema );
      c.exec( "ALTER TABLE runs ADD time REAL; ALTER TABLE runs ADD solved BOOLEAN; ALTER TABLE runs ADD status ENUM; ALTER TABLE runs ADD memory REAL;"
              "ALTER TABLE runs ADD solution_length REAL; ALTER TABLE runs ADD simplified_solution_length REAL; ALTER TABLE runs ADD graph_states INTEGER;"
              "ALTER TABLE progress ADD best_cost REAL; ALTER TABLE progress ADD iterations INTEGER;" );
      c.exec( "INSERT INTO experiments (id, name, timelimit, memorylimit, runcount, version, hostname) VALUES (1, 'large', 10, 1000, 12500, 'OMPL 1.6.0', 'h'), (2, 'large', 10, 1000, 12500, 'OMPL 1.7.0', 'h');"
              "INSERT INTO plannerConfigs (id, name, settings) VALUES (1, 'geometric_A', ''), (2, 'geometric_B', ''), (3, 'geometric_C', ''), (4, 'geometric_D', '');" );
      // Deterministic pseudo-random values; every 7th run fails.
      c.exec( "BEGIN; WITH RECURSIVE k(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM k WHERE i < 99999) "
              "INSERT INTO runs (id, experimentid, plannerid, time, solved, status, memory, solution_length, simplified_solution_length, graph_states) "
              "SELECT i + 1, 1 + (i / 4) % 2, 1 + i % 4, CASE WHEN i % 7 = 0 THEN 10.0 ELSE ((i * 7919) % 10007) / 1000.7 * (1 + i % 4) / 4.0 END, i % 7 <> 0, CASE WHEN i % 7 = 0 THEN 4 ELSE 6 END, "
              "10 + (i * 31) % 97, CASE WHEN i % 7 = 0 THEN NULL ELSE 1 + ((i * 13) % 101) / 10.0 END, CASE WHEN i % 7 = 0 THEN NULL ELSE 1 + ((i * 17) % 89) / 20.0 END, (i * 7) % 5000 FROM k; COMMIT;" );
      // 100 samples for each of 10,000 runs: a million progress rows.
      c.exec( "BEGIN; WITH RECURSIVE k(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM k WHERE i < 999999) "
              "INSERT INTO progress (runid, time, best_cost, iterations) SELECT 1 + (i / 100) * 10, 0.1 * (1 + i % 100) + ((i / 100) % 3) * 0.001, 10.0 / (1 + i % 100) + (i / 100) % 5, (i % 100) * 50 FROM k; COMMIT;" );
   }
   const auto start = std::chrono::steady_clock::now();
   const std::string html = report_string( db );
   const double seconds = std::chrono::duration< double >( std::chrono::steady_clock::now() - start ).count();
   report_options plain;
   plain.downloads = false;
   const std::string without = report_string( db, plain );
   std::cout << "100,000 runs, 1,000,000 progress rows: " << html.size() / 1024 << " KB in " << seconds << " s, " << without.size() / 1024 << " KB without downloads\n";
   EXPECT_LT( without.size(), 400u * 1024 ) << "plots must summarise, not list runs";
   // The downloads are the figures again and the data they draw: bounded as well.
   EXPECT_LT( html.size(), 800u * 1024 ) << "the CSVs must hold what the plots draw, not every run";
   EXPECT_LT( count( html, "<circle" ), 300u );
   expect_well_formed( html, tmp.path() );
   const auto rows = summary_rows( html );
   ASSERT_EQ( rows.size(), 4u );
   EXPECT_EQ( rows[ 0 ].version, "OMPL 1.7.0" ) << "the newest version is shown";
   EXPECT_EQ( rows[ 0 ].data.at( "runs" ), "12500" );
   EXPECT_NE( html.find( "Regression across versions" ), std::string::npos );
   EXPECT_NE( html.find( "data-progress=\"best_cost\"" ), std::string::npos );
}

}  // namespace
}  // namespace benchlog::report::test
