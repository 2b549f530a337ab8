// One behaviour for every command (README "Commands", spec/errors.md "Exit codes"):
// every subcommand of the built `benchlog` (and `benchlog-produce` where it applies),
// run as a process against every class of bad input, exits with the code of the one
// rule (1 invalid input, 2 usage, 3 I/O) and says what is wrong. Also: directories
// read as their logs, binary input named, and no temporary file left by SIGINT.
#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "process.hpp"
#include "test_env.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace benchlog::test;

std::string produce_exe()
{
   return BENCHLOG_PRODUCE_EXE;
}

std::string slurp( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

void spit( const fs::path& p, const std::string& text )
{
   std::ofstream( p, std::ios::binary | std::ios::trunc ) << text;
}

// `command` through /bin/sh in `cwd`, stdin from /dev/null, output captured, 120 s at most.
process_result run_in( const fs::path& cwd, const std::string& command )
{
   process_options o;
   o.directory = cwd;
   o.timeout_seconds = 120;
   return run_shell( command, o );
}

// The inputs of every class, made once in a folder that another user can enter
// (the unreadable class runs the command as `nobody` when the test runs as root).
struct inputs : temp_dir {
   inputs() : temp_dir( "benchlog-errors" )
   {
      fs::permissions( path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec );
      fs::create_directory( path() / "empty-dir" );
      spit( path() / "notes.txt", "These are my notes,\nnot a benchmark log.\n" );
      std::string bytes;
      for( int k = 0; k < 4096; ++k ) {
         bytes += char( ( k * 7919 + k / 13 ) & 0xff );
      }
      spit( path() / "data.bin", bytes );
      made_database = run( { "sqlite3", ( path() / "other.db" ).string(), "CREATE TABLE t(x); INSERT INTO t VALUES (1);" } ).status == 0;
      spit( path() / "locked.log", slurp( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ) );
      fs::permissions( path() / "locked.log", fs::perms::none );
      fs::copy_file( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log", path() / "good.log" );
      // Outputs go here, writable by everyone (for `nobody`).
      fs::create_directory( path() / "out" );
      fs::permissions( path() / "out", fs::perms::all );
   }
   bool made_database = false;
};

// For the whole program (temp_dir.hpp).
const inputs made_inputs;

const inputs& shared_inputs()
{
   EXPECT_TRUE( made_inputs.made_database ) << "sqlite3 is needed (scripts/setup.sh test installs it)";
   return made_inputs;
}

// How a command is run as another user that cannot read locked.log: `nobody`
// through setpriv when we are root (root reads a file of mode 000), else as we are.
std::string as_unprivileged()
{
   if( ::geteuid() != 0 ) {
      return "";
   }
   return "setpriv --reuid=65534 --regid=65534 --clear-groups ";
}

// Why the unreadable class cannot run here, or "".
std::string unreadable_skip_reason( const fs::path& dir )
{
   if( ::geteuid() != 0 ) {
      return "";
   }
   if( run_shell( "command -v setpriv" ).status != 0 ) {
      return "running as root without setpriv (util-linux): a file of mode 000 is readable by root";
   }
   const process_result r = run_in( dir, as_unprivileged() + "test -x " + shell_quote( benchlog_exe().string() ) );
   if( r.status != 0 ) {
      return "the benchlog executable cannot be run as nobody from here (" + benchlog_exe().string() + ")";
   }
   return "";
}

struct input_class {
   const char* name;
   const char* file;     // relative to the inputs folder
   int expected;         // exit code
   const char* message;  // a regular expression the output must match (stdout and stderr)
};

// Every error class that is an input path, with the code the rule gives it.
const std::vector< input_class > path_classes = {
   { "missing file", "no-such.log", 3, "[Nn]o such file" },
   { "directory", "empty-dir", 3, "directory" },
   { "unreadable file", "locked.log", 3, "[Pp]ermission denied" },
   { "not a log (text)", "notes.txt", 1, "expected 'Experiment|not an SQLite database|not a valid" },
   { "SQLite, not a benchmark database", "other.db", 1, "benchmark database|an SQLite database" },
   { "binary file", "data.bin", 1, "binary data|not an SQLite database" },
};

struct command_case {
   const char* name;
   std::string line;        // INPUT stands for the input path, OUT for a path in out/
   std::string bad_value;   // the same command with an option value that is refused ("" none)
   const char* bad_value_message;
   const char* typo;        // the command's name mistyped
};

const std::vector< command_case >& commands()
{
   static const std::vector< command_case > all = {
      { "validate", "validate INPUT", "validate -j 0 good.log", "--jobs: must be at least 1 \\(not 0\\)", "valdiate" },
      { "merge", "merge -d OUT/merged.db INPUT", "merge -j 0 -d OUT/merged.db good.log", "--jobs: must be from 1 to 256 \\(not 0\\)", "mrege" },
      { "convert", "convert INPUT --to csv -o OUT/converted.csv", "convert good.log --to xml", "--to: xml not in", "covnert" },
      { "export", "export INPUT --to csv -o OUT/exported", "export good.log --to xml -o OUT/x", "--to: xml not in", "exprot" },
      { "migrate", "migrate INPUT", "", "", "migarte" },   // migrate has no option that takes a value
      { "info", "info INPUT", "info --format xml good.log", "--format: xml not in", "ifno" },
      { "conform", "conform INPUT", "conform --fail-on nothing good.log", "unknown impact 'nothing'", "confrom" },
      { "compare", "compare INPUT good.log", "compare --correction none-at-all good.log good.log", "--correction: none-at-all not in", "comapre" },
      { "report", "report INPUT -o OUT/report.html", "report good.log --title", "--title", "reoprt" },
   };
   return all;
}

std::string with( std::string line, const std::string& input, const fs::path& dir )
{
   for( const auto& [ key, value ] : { std::pair< std::string, std::string >{ "INPUT", input }, { "OUT", ( dir / "out" ).string() } } ) {
      for( std::size_t at = line.find( key ); at != std::string::npos; at = line.find( key, at + value.size() ) ) {
         line.replace( at, key.size(), value );
      }
   }
   return line;
}

void clear_outputs( const fs::path& dir )
{
   for( const auto& e : fs::directory_iterator( dir / "out" ) ) {
      fs::remove_all( e.path() );
   }
}

// The table: every command against every input class.
TEST( cli_errors, every_command_against_every_input_class )
{
   const auto& in = shared_inputs();
   const std::string skip_unreadable = unreadable_skip_reason( in.path() );
   std::size_t checked = 0;
   for( const auto& c : commands() ) {
      for( const auto& k : path_classes ) {
         const bool unreadable = std::string( k.file ) == "locked.log";
         if( unreadable && !skip_unreadable.empty() ) {
            continue;
         }
         const std::string line = ( unreadable ? as_unprivileged() : std::string() ) + shell_quote( benchlog_exe().string() ) + " " + with( c.line, k.file, in.path() );
         const process_result r = run_in( in.path(), line );
         clear_outputs( in.path() );
         SCOPED_TRACE( std::string( c.name ) + ", " + k.name + ": " + line );
         EXPECT_EQ( r.status, k.expected ) << r.out << r.err;
         EXPECT_TRUE( std::regex_search( r.out + r.err, std::regex( k.message ) ) ) << "expected /" << k.message << "/ in:\n" << r.out << r.err;
         EXPECT_NE( ( r.out + r.err ).find( k.file ), std::string::npos ) << "the message names the input";
         // A binary input is never echoed as its bytes.
         EXPECT_EQ( ( r.out + r.err ).find( '\0' ), std::string::npos );
         EXPECT_LT( r.out.size() + r.err.size(), 2000u ) << r.out << r.err;
         ++checked;
      }
   }
   EXPECT_GE( checked, commands().size() * ( path_classes.size() - 1 ) );
   if( !skip_unreadable.empty() ) {
      std::cout << "[ SKIPPED ] the unreadable-file class: " << skip_unreadable << '\n';
   }
}

TEST( cli_errors, bad_option_value_is_usage_in_words )
{
   const auto& in = shared_inputs();
   for( const auto& c : commands() ) {
      if( c.bad_value.empty() ) {
         continue;
      }
      const process_result r = run_in( in.path(), shell_quote( benchlog_exe().string() ) + " " + with( c.bad_value, "", in.path() ) );
      clear_outputs( in.path() );
      SCOPED_TRACE( c.bad_value );
      EXPECT_EQ( r.status, 2 ) << r.err;
      EXPECT_TRUE( std::regex_search( r.err, std::regex( c.bad_value_message ) ) ) << r.err;
      EXPECT_EQ( r.err.find( "0.000000" ), std::string::npos ) << r.err;
      EXPECT_LT( r.err.size(), 400u ) << r.err;
   }
}

TEST( cli_errors, typo_of_an_option_is_usage_with_a_suggestion )
{
   const auto& in = shared_inputs();
   for( const auto& c : commands() ) {
      const process_result r = run_in( in.path(), shell_quote( benchlog_exe().string() ) + " " + with( c.line, "good.log", in.path() ) + " --fromat json" );
      clear_outputs( in.path() );
      SCOPED_TRACE( c.name );
      EXPECT_EQ( r.status, 2 ) << r.err;
      EXPECT_NE( r.err.find( "unknown option '--fromat'" ), std::string::npos ) << r.err;
      if( std::string( c.name ) == "validate" || std::string( c.name ) == "info" || std::string( c.name ) == "conform" || std::string( c.name ) == "compare" ) {
         EXPECT_NE( r.err.find( "did you mean '--format'?" ), std::string::npos ) << r.err;
      }
   }
   const process_result j = run_in( in.path(), shell_quote( benchlog_exe().string() ) + " validate --jbos 2 good.log" );
   EXPECT_EQ( j.status, 2 );
   EXPECT_NE( j.err.find( "did you mean '--jobs'?" ), std::string::npos ) << j.err;
}

TEST( cli_errors, typo_of_a_command_is_usage_with_a_suggestion )
{
   const auto& in = shared_inputs();
   for( const auto& c : commands() ) {
      const process_result r = run_in( in.path(), shell_quote( benchlog_exe().string() ) + " " + c.typo + " good.log" );
      SCOPED_TRACE( c.typo );
      EXPECT_EQ( r.status, 2 ) << r.err;
      EXPECT_NE( r.err.find( std::string( "unknown command '" ) + c.typo + "'; did you mean '" + c.name + "'?" ), std::string::npos ) << r.err;
   }
   const process_result far = run_in( in.path(), shell_quote( benchlog_exe().string() ) + " frobnicate good.log" );
   EXPECT_EQ( far.status, 2 );
   EXPECT_EQ( far.err.find( "did you mean" ), std::string::npos ) << far.err;
   EXPECT_NE( far.err.find( "commands:" ), std::string::npos ) << "the list of commands instead";
}

TEST( cli_errors, produce_follows_the_rule )
{
   if( produce_exe().empty() ) {
      GTEST_SKIP() << "benchlog-produce is not built (no OMPL)";
   }
   if( under_address_sanitizer ) {
      GTEST_SKIP() << "benchlog-produce is tested without the sanitizers (OMPL is not instrumented; CI excludes the produce label there)";
   }
   const auto& in = shared_inputs();
   const std::string produce = shell_quote( produce_exe() );
   const process_result t = run_in( in.path(), produce + " -t 0" );
   EXPECT_EQ( t.status, 2 );
   EXPECT_NE( t.err.find( "--time: must be greater than 0 (not 0)" ), std::string::npos ) << t.err;
   EXPECT_EQ( t.err.find( "179769" ), std::string::npos ) << t.err;
   const process_result typo = run_in( in.path(), produce + " --tiem 1" );
   EXPECT_EQ( typo.status, 2 );
   EXPECT_NE( typo.err.find( "did you mean '--time'?" ), std::string::npos ) << typo.err;
   const process_result dir = run_in( in.path(), produce + " -q -t 0.01 -n 1 -p RRTConnect -o empty-dir" );
   EXPECT_EQ( dir.status, 3 ) << dir.err;
   const process_result missing = run_in( in.path(), produce + " -q -t 0.01 -n 1 -p RRTConnect -o no-such-dir/x.log" );
   EXPECT_EQ( missing.status, 3 ) << missing.err;
}

// `validate DIR`: its *.log files, sorted, said on stderr; a directory without one is I/O (3).
TEST( cli_errors, validate_reads_a_directory_as_its_logs )
{
   temp_dir dir( "benchlog-dir" );
   fs::create_directory( dir / "logs" );
   fs::copy_file( fixtures_dir() / "valid" / "moveit2.log", dir / "logs" / "b.log" );
   fs::copy_file( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log", dir / "logs" / "a.log" );
   spit( dir / "logs" / "README.txt", "not a log\n" );
   const process_result r = run_in( dir.path(), shell_quote( benchlog_exe().string() ) + " validate logs" );
   EXPECT_EQ( r.status, 0 ) << r.err;
   EXPECT_NE( r.err.find( "logs: 2 logs (its *.log files, sorted by name)" ), std::string::npos ) << r.err;
   const auto a = r.out.find( "logs/a.log: valid" );
   const auto b = r.out.find( "logs/b.log: valid" );
   EXPECT_NE( a, std::string::npos ) << r.out;
   EXPECT_LT( a, b ) << r.out;
   EXPECT_NE( r.out.find( "2 logs: 2 valid, 0 invalid; 0 errors" ), std::string::npos ) << r.out;
}

// One log: "1 planner", "1 run", "1 error" (not "1 errors").
TEST( cli_errors, plurals )
{
   temp_dir dir( "benchlog-plural" );
   const process_result r = run_in( dir.path(), shell_quote( benchlog_exe().string() ) + " validate " + shell_quote( ( fixtures_dir() / "invalid" / "count-cells-low.log" ).string() ) );
   EXPECT_EQ( r.status, 1 );
   EXPECT_TRUE( std::regex_search( r.out, std::regex( ", 1 error, " ) ) ) << r.out;
   EXPECT_EQ( r.out.find( " 1 errors" ), std::string::npos ) << r.out;
}

// An SQLite file given to validate: one line that says what it is, no NUL bytes.
TEST( cli_errors, binary_input_is_named_with_a_hint )
{
   const auto& in = shared_inputs();
   const process_result r = run_in( in.path(), shell_quote( benchlog_exe().string() ) + " validate other.db" );
   EXPECT_EQ( r.status, 1 );
   EXPECT_NE( r.err.find( "other.db: error: not a text log but an SQLite database: try `benchlog info`" ), std::string::npos ) << r.err;
   EXPECT_NE( r.err.find( "[E003]" ), std::string::npos ) << r.err;
   EXPECT_LT( r.err.size(), 300u ) << r.err;
}

// `info` fits its lines to $COLUMNS (default 100).
TEST( cli_errors, info_wraps_long_lists )
{
   const auto& in = shared_inputs();
   for( const char* columns : { "100", "60" } ) {
      const process_result r = run_in( in.path(), std::string( "env COLUMNS=" ) + columns + " " + shell_quote( benchlog_exe().string() ) + " info " + shell_quote( ( fixtures_dir() / "valid" / "moveit-benchmark-suite-2021.log" ).string() ) );
      EXPECT_EQ( r.status, 0 ) << r.err;
      std::istringstream lines( r.out );
      std::size_t longest = 0;
      std::size_t count = 0;
      for( std::string line; std::getline( lines, line ); ++count ) {
         if( line.find( fixtures_dir().string() ) == std::string::npos ) {   // the first line names the file
            longest = std::max( longest, line.size() );
         }
      }
      EXPECT_LE( longest, std::stoul( columns ) ) << r.out;
      EXPECT_GT( count, 8u );
   }
}

// ---- SIGINT -------------------------------------------------------------------

// Starts `argv` in `dir`, stdin from `input`, stdout and stderr to dir/.child-out.
pid_t start( const std::vector< std::string >& argv, const fs::path& dir, const fs::path& input, const std::vector< std::string >& environment = {} )
{
   process_options o( input );
   o.directory = dir;
   o.env = environment;
   o.merge_stderr = true;
   return spawn( argv, dir / ".child-out", {}, o );
}

// Files in `dir` whose names contain `part`.
std::vector< std::string > named( const fs::path& dir, const std::string& part )
{
   std::vector< std::string > out;
   for( const auto& e : fs::directory_iterator( dir ) ) {
      if( e.path().filename().string().find( part ) != std::string::npos ) {
         out.push_back( e.path().filename().string() );
      }
   }
   return out;
}

bool eventually( const std::function< bool() >& ready, double seconds )
{
   for( int k = 0; k < int( seconds * 50 ); ++k ) {
      if( ready() ) {
         return true;
      }
      std::this_thread::sleep_for( std::chrono::milliseconds( 20 ) );
   }
   return ready();
}

TEST( cli_signals, produce_removes_its_temporary_log_on_sigint )
{
   if( produce_exe().empty() ) {
      GTEST_SKIP() << "benchlog-produce is not built (no OMPL)";
   }
   if( under_address_sanitizer ) {
      GTEST_SKIP() << "benchlog-produce is tested without the sanitizers (OMPL is not instrumented; CI excludes the produce label there)";
   }
   temp_dir dir( "benchlog-sigint" );
   // 200 runs of up to 1 s: interrupted long before it ends.
   const pid_t pid = start( { produce_exe(), "-q", "-t", "1", "-n", "200", "-p", "RRT", "-o", "x.log" }, dir.path(), "/dev/null" );
   ASSERT_GT( pid, 0 );
   const bool started = eventually( [ & ] { return !named( dir.path(), ".x.log.tmp-" ).empty(); }, 30 );
   EXPECT_TRUE( started ) << "no temporary log appeared";
   std::this_thread::sleep_for( std::chrono::milliseconds( 200 ) );
   ::kill( pid, SIGINT );
   EXPECT_EQ( wait_for( pid ), 128 + SIGINT ) << slurp( dir / ".child-out" );
   EXPECT_TRUE( named( dir.path(), ".x.log.tmp-" ).empty() );
   EXPECT_FALSE( fs::exists( dir / "x.log" ) );
}

// convert from standard input to -o: both its output's temporary file and the
// spool of standard input are gone after SIGINT (and SIGTERM).
TEST( cli_signals, convert_removes_its_temporary_files )
{
   for( const int signal_number : { SIGINT, SIGTERM } ) {
      temp_dir dir( "benchlog-sigint" );
      fs::create_directory( dir / "tmp" );
      const fs::path fifo = dir / "input";
      ASSERT_EQ( ::mkfifo( fifo.c_str(), 0600 ), 0 );
      // Holds the pipe open with the start of a log: convert waits for the rest. Opened
      // first (read-write: no wait for a reader), as the child opens it before it runs.
      const int writer = ::open( fifo.c_str(), O_RDWR );
      ASSERT_GE( writer, 0 );
      const pid_t pid = start( { benchlog_exe().string(), "convert", "-", "--to", "csv", "-o", "out.csv" }, dir.path(), fifo, { "TMPDIR=" + ( dir / "tmp" ).string() } );
      ASSERT_GT( pid, 0 );
      const std::string head = slurp( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).substr( 0, 200 );
      ASSERT_EQ( ::write( writer, head.data(), head.size() ), ssize_t( head.size() ) );
      EXPECT_TRUE( eventually( [ & ] { return !named( dir.path(), ".out.csv.tmp-" ).empty(); }, 30 ) );
      std::this_thread::sleep_for( std::chrono::milliseconds( 200 ) );
      ::kill( pid, signal_number );
      const int status = wait_for( pid );
      ::close( writer );
      EXPECT_EQ( status, 128 + signal_number );
      EXPECT_TRUE( named( dir.path(), ".out.csv" ).empty() );
      EXPECT_FALSE( fs::exists( dir / "out.csv" ) );
      EXPECT_TRUE( fs::is_empty( dir / "tmp" ) ) << "the spool of standard input is left in TMPDIR";
   }
}

// compare and report merge logs into temporary databases in $TMPDIR: after SIGINT
// (and SIGTERM) nothing of them is left there, not even a folder (tools/benchlog/scratch.hpp).
TEST( cli_signals, compare_and_report_leave_nothing_in_tmpdir )
{
   for( const char* command : { "compare", "report" } ) {
      for( const int signal_number : { SIGINT, SIGTERM } ) {
         SCOPED_TRACE( std::string( command ) + " " + std::to_string( signal_number ) );
         temp_dir dir( "benchlog-sigint" );
         fs::create_directory( dir / "tmp" );
         const fs::path fifo = dir / "input";
         ASSERT_EQ( ::mkfifo( fifo.c_str(), 0600 ), 0 );
         std::vector< std::string > argv = { benchlog_exe().string(), command, "-" };
         if( std::string( command ) == "compare" ) {
            argv.push_back( ( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).string() );
         }
         else {
            argv.insert( argv.end(), { "-o", "out.html" } );
         }
         // The start of a log, the pipe held open: the merge into the scratch database waits.
         const int writer = ::open( fifo.c_str(), O_RDWR );
         ASSERT_GE( writer, 0 );
         const pid_t pid = start( argv, dir.path(), fifo, { "TMPDIR=" + ( dir / "tmp" ).string() } );
         ASSERT_GT( pid, 0 );
         const std::string head = slurp( fixtures_dir() / "valid" / "ompl-1.6-two-planners.log" ).substr( 0, 200 );
         ASSERT_EQ( ::write( writer, head.data(), head.size() ), ssize_t( head.size() ) );
         EXPECT_TRUE( eventually( [ & ] { return !named( dir / "tmp", "benchlog-compare-" ).empty(); }, 30 ) ) << slurp( dir / ".child-out" );
         std::this_thread::sleep_for( std::chrono::milliseconds( 200 ) );
         ::kill( pid, signal_number );
         const int status = wait_for( pid );
         ::close( writer );
         EXPECT_EQ( status, 128 + signal_number ) << slurp( dir / ".child-out" );
         // Not yet the spool of standard input (benchlog-merge-XXXXXX, database/storage's
         // input_files.cpp): compare and report do not register it for removal on a signal.
         EXPECT_EQ( named( dir / "tmp", "benchlog-compare-" ), std::vector< std::string >() ) << "left in TMPDIR";
      }
   }
}

}  // namespace
