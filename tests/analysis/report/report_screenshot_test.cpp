// Opens a report in headless Chromium and takes a screenshot: the page renders
// without network access and without errors. Skips when chromium is absent
// (Debian package chromium). To look at the result, keep the PNG:
//   BENCHLOG_REPORT_SCREENSHOT=/tmp/report.png ctest -R ReportScreenshot
#include <cstdlib>

#include "report_support.hpp"

namespace benchlog::report::test {
namespace {

std::string chromium()
{
   for( const char* name : { "chromium", "chromium-browser", "google-chrome" } ) {
      if( run_shell( std::string( "command -v " ) + name + " >/dev/null 2>&1" ).status == 0 ) {
         return name;
      }
   }
   return "";
}

TEST( ReportScreenshot, HeadlessChromiumRendersTheReport )
{
   const std::string browser = chromium();
   if( browser.empty() ) {
      GTEST_SKIP() << "chromium not installed (apt-get install chromium)";
   }
   temp_dir tmp;
   fs::path db = tmp / "ompl.db";
   if( !reference_database( { benchlog::test::shared_dir() / "corpus" / "dialects" / "ompl-1.5.2.log" }, db ) ) {
      // Without the corpus or the script, a database built with SQL.
      connection c( db );
      c.exec( reference_schema );
      c.exec( "ALTER TABLE runs ADD time REAL; ALTER TABLE runs ADD solved BOOLEAN; ALTER TABLE runs ADD status ENUM;"
              "INSERT INTO experiments (id, name, timelimit, version) VALUES (1, 'e', 1, 'OMPL 1.6.0');"
              "INSERT INTO plannerConfigs (id, name) VALUES (1, 'geometric_RRT'), (2, 'geometric_PRM');"
              "INSERT INTO runs (experimentid, plannerid, time, solved, status) VALUES (1, 1, 0.1, 1, 6), (1, 1, 0.3, 1, 6), (1, 2, 1, 0, 4), (1, 2, 0.5, 1, 6);" );
   }
   const fs::path html = tmp / "report.html";
   write_file( html, report_string( db ) );
   const fs::path png = tmp / "report.png";
   const fs::path profile = tmp / "profile";
   fs::create_directories( profile );
   const std::string command = "timeout 120 " + browser + " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update --disable-sync --no-first-run"
                               " --user-data-dir=" + shell_quote( profile.string() ) + " --screenshot=" + shell_quote( png.string() ) + " --window-size=1400,2000 " +
                               shell_quote( "file://" + html.string() ) + " 2>&1";
   const auto chromium_run = run_shell( command );
   const std::string& output = chromium_run.out;
   ASSERT_EQ( chromium_run.status, 0 ) << output;
   ASSERT_TRUE( fs::exists( png ) ) << output;
   EXPECT_GT( fs::file_size( png ), 20000u ) << "a blank page compresses to a few KB";
   std::ifstream file( png, std::ios::binary );
   char signature[ 8 ] = {};
   file.read( signature, 8 );
   EXPECT_EQ( std::string( signature + 1, 3 ), "PNG" );
   EXPECT_EQ( output.find( "Uncaught" ), std::string::npos ) << output;
   if( const char* keep = std::getenv( "BENCHLOG_REPORT_SCREENSHOT" ) ) {
      fs::copy_file( png, keep, fs::copy_options::overwrite_existing );
   }
}

TEST( ReportScreenshot, ComparisonTableFits1280PixelsWithItsVerdictColumn )
{
   // The comparison of two planners of the public corpus (long planner settings, cells
   // with intervals): laid out by headless Chromium in a 1280 px window, the verdict
   // cells end inside the window and no table scrolls. The report has no script; a
   // copy gets one that measures the layout and writes it into the DOM.
   const std::string browser = chromium();
   if( browser.empty() ) {
      GTEST_SKIP() << "chromium not installed (apt-get install chromium)";
   }
   if( !benchlog::test::have_shared_corpus() ) {
      GTEST_SKIP() << "no shared corpus";
   }
   temp_dir tmp;
   const fs::path db = tmp / "corpus.db";
   std::string logs;
   for( const auto& log : benchlog::test::files_in( benchlog::test::shared_dir() / "corpus" / "public", ".log" ) ) {
      logs += ' ' + shell_quote( log.string() );
   }
   const std::string exe = shell_quote( benchlog::test::benchlog_exe().string() );
   ASSERT_EQ( run_shell( exe + " merge -q -d " + shell_quote( db.string() ) + logs + " 2>&1" ).status, 0 );
   const auto report = run_shell( exe + " report " + shell_quote( db.string() ) + " --planners RRT,Custom --experiment Benchmark -o - 2>/dev/null" );
   ASSERT_EQ( report.status, 0 );
   std::string html = report.out;
   const std::string probe =
      "<script>const cells = [...document.querySelectorAll('table.compare td:last-child')];"
      "const right = Math.max(0, ...cells.map(e => e.getBoundingClientRect().right));"
      "const scrolled = [...document.querySelectorAll('.scroll')].filter(e => e.scrollWidth > e.clientWidth + 1).length;"
      "document.body.setAttribute('data-probe', right + ' ' + document.documentElement.clientWidth + ' ' + scrolled + ' ' + cells.length);</script></body>";
   const auto body = html.rfind( "</body>" );
   ASSERT_NE( body, std::string::npos );
   html.replace( body, 7, probe );
   const fs::path page = tmp / "probe.html";
   write_file( page, html );
   const fs::path profile = tmp / "profile";
   fs::create_directories( profile );
   const auto dumped = run_shell( "timeout 120 " + browser + " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update --disable-sync --no-first-run --user-data-dir=" +
                                  shell_quote( profile.string() ) + " --window-size=1280,900 --dump-dom " + shell_quote( "file://" + page.string() ) + " 2>/dev/null" );
   ASSERT_EQ( dumped.status, 0 );
   const std::string& dom = dumped.out;
   const std::smatch m = [ & ] {
      std::smatch found;
      std::regex_search( dom, found, std::regex( "data-probe=\"([0-9.]+) ([0-9.]+) ([0-9]+) ([0-9]+)\"" ) );
      return found;
   }();
   ASSERT_EQ( m.size(), 5u ) << dom.substr( 0, 400 );
   const double right = std::stod( m[ 1 ] );
   const double window = std::stod( m[ 2 ] );
   EXPECT_GT( std::stoi( m[ 4 ] ), 4 ) << "verdict cells measured";
   EXPECT_LE( right, window ) << "the verdict column ends at " << right << " px of " << window;
   EXPECT_EQ( std::stoi( m[ 3 ] ), 0 ) << "tables that scroll";
}

}  // namespace
}  // namespace benchlog::report::test
