// benchlog-produce: runs ompl::tools::Benchmark (Debian's OMPL 1.5.2) on a built-in
// problem and writes the plain-text benchmark log, so that anyone can make real logs.
#include "planners.hpp"
#include "problems.hpp"
#include "spec.hpp"

#include "cli_text.hpp"
#include "benchlog/atomic_file.hpp"
#include "output.hpp"

#include <CLI/CLI.hpp>
#include <ompl/config.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <fcntl.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace benchlog::produce {

namespace {

enum exit_code : int {
   exit_ok = 0,
   exit_failed = 1,  // OMPL recorded nothing
   exit_usage = 2,   // bad command line
   exit_io = 3       // the log cannot be written
};

constexpr const char* program = "benchlog-produce";
constexpr const char* default_output = "benchlog-default.log";

// OMPL's default handler prints information on stdout; the log may go there (-o -).
class stderr_output : public ompl::msg::OutputHandler
{
public:
   void log( const std::string& text, ompl::msg::LogLevel level, const char* /*file*/, int /*line*/ ) override
   {
      static const char* const names[] = { "debug", "info", "warning", "error" };
      const auto index = std::clamp( static_cast< int >( level ), 0, 3 );
      std::cerr << "ompl: " << names[ index ] << ": " << text << '\n';
   }
};

struct options {
   std::string problem = default_problem;
   std::vector< std::string > planners;
   std::vector< std::string > parameters;
   std::vector< std::string > properties;
   double time = 0.5;
   double memory = 4096.0;
   unsigned int runs = 5;
   bool has_seed = false;
   std::string seed;  // checked by parse_seed: CLI11 takes "-1" for an unsigned number
   std::string experiment;
   std::string output = default_output;
   double progress_interval = 0.05;
   bool no_simplify = false;
   bool verbose = false;
   bool quiet = false;
   bool list_problems = false;
   bool list_planners = false;
   std::string list_params;
   bool version = false;
};

// ---- Experiment properties: "NAME TYPE=VALUE" ----

struct property {
   std::string name;  // words separated by single spaces
   std::string type;
   std::string value;
};

std::vector< std::string > words( const std::string& s )
{
   std::istringstream in( s );
   std::vector< std::string > out;
   for( std::string w; in >> w; ) {
      out.push_back( w );
   }
   return out;
}

// Only what ompl_benchmark_statistics can turn into a column: it drops the spaces of the
// name, maps '-' to '_' and pastes the result and the type into ALTER TABLE unquoted.
property parse_property( const std::string& text )
{
   const auto complain = [ & ]( const std::string& why ) { return usage_error( "--property '" + text + "': " + why ); };
   const auto equals = text.find( '=' );
   if( equals == std::string::npos ) {
      throw complain( "expected \"NAME TYPE=VALUE\", e.g. \"obstacles INTEGER=3\"" );
   }
   auto name_words = words( text.substr( 0, equals ) );
   if( name_words.size() < 2 ) {
      throw complain( "expected \"NAME TYPE=VALUE\" (TYPE is INTEGER, REAL, BOOLEAN or TEXT)" );
   }
   property p;
   p.type = name_words.back();
   std::transform( p.type.begin(), p.type.end(), p.type.begin(), []( unsigned char c ) { return static_cast< char >( std::toupper( c ) ); } );
   if( p.type != "INTEGER" && p.type != "REAL" && p.type != "BOOLEAN" && p.type != "TEXT" ) {
      throw complain( "unknown type '" + name_words.back() + "' (INTEGER, REAL, BOOLEAN or TEXT)" );
   }
   name_words.pop_back();
   std::string column;
   for( const auto& w : name_words ) {
      for( const char c : w ) {
         if( !std::isalnum( static_cast< unsigned char >( c ) ) && c != '_' && c != '-' ) {
            throw complain( std::string( "the name may hold letters, digits, '_' and '-' only, not '" ) + c + "'" );
         }
      }
      p.name += ( p.name.empty() ? "" : " " ) + w;
      column += w;
   }
   if( std::isdigit( static_cast< unsigned char >( column.front() ) ) || column.front() == '-' ) {
      throw complain( "the name must start with a letter or '_'" );
   }

   const auto first = text.find_first_not_of( " \t", equals + 1 );
   p.value = first == std::string::npos ? std::string() : text.substr( first, text.find_last_not_of( " \t" ) - first + 1 );
   if( p.value.empty() ) {
      throw complain( "empty value" );
   }
   if( p.value.find_first_of( "\r\n" ) != std::string::npos || p.value.find( " = " ) != std::string::npos ) {
      throw complain( "the value may not contain a line break or \" = \"" );
   }
   char* end = nullptr;
   if( p.type == "INTEGER" ) {
      errno = 0;
      static_cast< void >( std::strtoll( p.value.c_str(), &end, 10 ) );
      if( end == p.value.c_str() || *end != '\0' || errno == ERANGE ) {
         throw complain( "'" + p.value + "' is not an INTEGER" );
      }
   }
   else if( p.type == "REAL" ) {
      const double v = std::strtod( p.value.c_str(), &end );
      if( end == p.value.c_str() || *end != '\0' || !std::isfinite( v ) ) {
         throw complain( "'" + p.value + "' is not a finite REAL" );
      }
   }
   else if( p.type == "BOOLEAN" ) {
      if( p.value == "1" || p.value == "true" ) {
         p.value = "1";
      }
      else if( p.value == "0" || p.value == "false" ) {
         p.value = "0";
      }
      else {
         throw complain( "a BOOLEAN is 0, 1, true or false" );
      }
   }
   return p;
}

std::uint_fast32_t parse_seed( const std::string& text )
{
   std::uint_fast32_t seed = 0;
   const auto end = text.data() + text.size();
   const auto [ ptr, ec ] = std::from_chars( text.data(), end, seed );
   if( text.empty() || !std::isdigit( static_cast< unsigned char >( text.front() ) ) || ec != std::errc() || ptr != end ) {
      throw usage_error( "--seed '" + text + "': expected a whole number from 1 to " + std::to_string( std::numeric_limits< std::uint_fast32_t >::max() ) );
   }
   if( seed == 0 ) {
      throw usage_error( "--seed: OMPL cannot use the seed 0" );
   }
   return seed;
}

// The experiments column ompl_benchmark_statistics makes of a property name.
std::string column_of( const std::string& name )
{
   std::string column;
   for( const char c : name ) {
      if( c != ' ' ) {
         column += c == '-' ? '_' : c;
      }
   }
   return column;
}

// ---- Listings (stdout) ----

void list_problems( std::ostream& out )
{
   for( const auto& info : problem_catalog() ) {
      out << info.name << " (" << to_string( info.kind ) << "): " << info.summary << '\n';
      for( const auto& parameter : info.parameters ) {
         out << "    " << parameter.name << '=' << parameter.value << "  " << parameter.type << " in [" << parameter.min << ", " << parameter.max << "], " << parameter.description << '\n';
      }
      out << "    default planners:";
      for( const auto& planner : info.default_planners ) {
         out << ' ' << planner;
      }
      out << '\n';
   }
}

void list_planners( std::ostream& out )
{
   // Specs come from instances, so build one problem of each kind.
   const problem geometric = make_problem( { default_problem, {}, {} } );
   const problem control = make_problem( { "car", {}, {} } );
   for( const auto& info : planner_catalog() ) {
      const auto planner = info.make( info.kind == planner_kind::geometric ? geometric : control );
      const auto& specs = planner->getSpecs();
      std::ostringstream line;
      line << std::left << std::setw( 10 ) << to_string( info.kind ) << ' ' << std::setw( 22 ) << info.name;
      std::string traits;
      if( specs.optimizingPaths ) {
         traits += " optimizing";
      }
      if( specs.approximateSolutions ) {
         traits += " approximate";
      }
      if( specs.multithreaded ) {
         traits += " multithreaded";
      }
      line << traits;
      const auto text = line.str();
      out << text.substr( 0, text.find_last_not_of( ' ' ) + 1 ) << '\n';
   }
}

void list_params( const std::string& planner_spec, const problem& p, std::ostream& out )
{
   std::ostringstream ignored;
   const auto planners = make_planners( { planner_spec }, {}, p, ignored );
   for( const auto& planner : planners ) {
      std::map< std::string, std::string > values;
      planner->params().getParams( values );
      out << to_string( p.kind() ) << '_' << planner->getName() << " (" << values.size() << " parameters, values before setup):\n";
      for( const auto& [ name, value ] : values ) {
         out << "  " << name << " = " << value;
         const auto& suggestion = planner->params()[ name ].getRangeSuggestion();
         if( !suggestion.empty() ) {
            out << "  (range " << suggestion << ')';
         }
         out << '\n';
      }
   }
}

// ---- Writing the log ----

// Writes through a temporary file beside the target, renamed at the end, so a failed
// or interrupted run never leaves half a log under the final name.
class log_file
{
public:
   // A detail::atomic_file beside the target (synced, renamed, the directory synced:
   // tests/durability), removed on SIGINT, SIGTERM and SIGHUP too (output.hpp).
   explicit log_file( const std::string& target ) : file_( target )
   {
      if( file_.ok() ) {
         interrupt_guard_ = std::make_unique< benchlog::cli::removed_on_interrupt >( file_.path() );
         out_.open( file_.path() );
      }
   }

   log_file( const log_file& ) = delete;
   log_file& operator=( const log_file& ) = delete;

   bool good() const { return file_.ok() && out_.good(); }
   std::ostream& stream() { return out_; }

   bool commit( std::string& error )
   {
      out_.flush();
      out_.close();
      if( out_.fail() ) {
         error = "cannot write " + file_.path();
         return false;
      }
      if( !file_.commit() ) {
         error = file_.error();
         return false;
      }
      return true;
   }

private:
   benchlog::detail::atomic_file file_;
   std::unique_ptr< benchlog::cli::removed_on_interrupt > interrupt_guard_;
   std::ofstream out_;
};

int produce( const options& o )
{
   if( o.has_seed ) {
      ompl::RNG::setSeed( parse_seed( o.seed ) );  // before anything random exists
   }

   auto p = make_problem( [ & ] {
      auto specs = parse_spec( o.problem );
      if( specs.size() != 1 ) {
         throw usage_error( "--problem '" + o.problem + "': a problem takes one value per parameter" );
      }
      return specs.front();
   }() );

   std::vector< property > properties;
   for( const auto& parameter : p.parameters ) {
      properties.push_back( { parameter.name, parameter.type, parameter.value } );
   }
   for( const auto& text : o.properties ) {
      auto property = parse_property( text );
      for( const auto& other : properties ) {
         if( column_of( other.name ) == column_of( property.name ) ) {
            const bool from_problem = std::any_of( p.parameters.begin(), p.parameters.end(), [ & ]( const problem_parameter& q ) { return q.name == property.name; } );
            throw usage_error( "--property '" + text + "': " + ( from_problem ? "problem " + p.info->name + " records '" + other.name + "' itself; set it with --problem " + p.info->name + ":" + other.name + "=VALUE" : "'" + other.name + "' and '" + property.name + "' make the same column, " + column_of( property.name ) + ", in ompl_benchmark_statistics" ) );
         }
      }
      properties.push_back( std::move( property ) );
   }

   const auto planner_specs = o.planners.empty() ? p.info->default_planners : o.planners;
   const auto planners = make_planners( planner_specs, o.parameters, p, std::cerr );

   const std::string experiment = o.experiment.empty() ? p.info->name : o.experiment;
   if( experiment.find_first_of( " \t" ) != std::string::npos && !o.quiet ) {
      std::cerr << program << ": warning: ompl_benchmark_statistics keeps only the last word of the experiment name '" << experiment << "'\n";
   }
   if( experiment.find_first_of( "\r\n" ) != std::string::npos ) {
      throw usage_error( "the experiment name may not contain a line break" );
   }

   // Fail on an unwritable output before spending time on planning.
   const bool to_stdout = o.output == "-";
   std::unique_ptr< log_file > file;
   if( !to_stdout ) {
      std::error_code ec;
      if( fs::is_directory( o.output, ec ) ) {
         std::cerr << program << ": error: " << o.output << " is a directory\n";
         return exit_io;
      }
      file = std::make_unique< log_file >( o.output );
      if( !file->good() ) {
         std::cerr << program << ": error: cannot open " << o.output << " for writing\n";
         return exit_io;
      }
   }

   std::unique_ptr< ompl::tools::Benchmark > benchmark;
   if( p.geometric ) {
      benchmark = std::make_unique< ompl::tools::Benchmark >( *p.geometric, experiment );
   }
   else {
      benchmark = std::make_unique< ompl::tools::Benchmark >( *p.control, experiment );
   }
   for( const auto& property : properties ) {
      benchmark->addExperimentParameter( property.name, property.type, property.value );
   }
   for( const auto& planner : planners ) {
      benchmark->addPlanner( planner );
   }
   if( o.verbose ) {
      auto* b = benchmark.get();
      benchmark->setPreRunEvent( [ b ]( const ob::PlannerPtr& planner ) {
         std::cerr << program << ": " << planner->getName() << " run " << b->getStatus().activeRun + 1 << '\n';
      } );
   }

   // No progress bar (stdout) and no console file (OMPL names it with colons and spaces).
   ompl::tools::Benchmark::Request request( o.time, o.memory, o.runs, o.progress_interval, false, false, !o.no_simplify );
   const auto started = std::chrono::steady_clock::now();
   benchmark->benchmark( request );
   const std::chrono::duration< double > elapsed = std::chrono::steady_clock::now() - started;

   const auto& data = benchmark->getRecordedExperimentData();
   if( data.planners.empty() ) {
      std::cerr << program << ": error: OMPL recorded no data (see its messages above)\n";
      return exit_failed;
   }
   std::ostream& out = to_stdout ? std::cout : file->stream();
   if( !benchmark->saveResultsToStream( out ) ) {
      std::cerr << program << ": error: OMPL could not write the log\n";
      return exit_io;
   }
   std::string error;
   if( to_stdout ) {
      std::cout.flush();
   }
   else if( !file->commit( error ) ) {
      std::cerr << program << ": error: " << error << '\n';
      return exit_io;
   }
   if( !o.quiet ) {
      std::size_t runs = 0;
      for( const auto& planner : data.planners ) {
         runs += planner.runs.size();
      }
      std::cerr << program << ": wrote " << ( to_stdout ? std::string( "the log to stdout" ) : o.output ) << " (" << p.info->name << ": " << data.planners.size() << " planners, " << runs << " runs, " << std::fixed << std::setprecision( 1 ) << elapsed.count() << " s)\n";
   }
   return exit_ok;
}

int run( int argc, char** argv )
{
   CLI::App app( "Benchmark OMPL planners on a built-in problem and write the OMPL benchmark log.\n"
                 "Without options: problem maze, its default planners, 5 runs of 0.5 s, log benchlog-default.log.",
                 program );
   options o;
   app.add_option( "--problem", o.problem, "Problem and its parameters: NAME[:KEY=VALUE,...] (see --list-problems)" )->type_name( "SPEC" )->capture_default_str();
   app.add_option( "-p,--planner", o.planners, "Planner to benchmark, repeatable: NAME[:KEY=VALUE[|VALUE...],...][@LABEL]; VALUE|VALUE sweeps (default: the problem's default planners)" )->type_name( "SPEC" );
   app.add_option( "--param", o.parameters, "Planner parameter, repeatable: PLANNER.KEY=VALUE, PLANNER being a class (all its instances) or an instance name" )->type_name( "SETTING" );
   app.add_option( "--property", o.properties, "Experiment property, repeatable: \"NAME TYPE=VALUE\", TYPE one of INTEGER REAL BOOLEAN TEXT" )->type_name( "PROPERTY" );
   app.add_option( "-t,--time", o.time, "Time limit per run, seconds" )->check( CLI::PositiveNumber )->capture_default_str();
   app.add_option( "-m,--memory", o.memory, "Memory limit per run, MB" )->check( CLI::PositiveNumber )->capture_default_str();
   app.add_option( "-n,--runs", o.runs, "Runs per planner (0: as many as fit in the time limit)" )->capture_default_str();
   app.add_option( "-s,--seed", o.seed, "Random seed, > 0 (default: chosen by OMPL, recorded in the log)" )->type_name( "UINT" );
   app.add_option( "-e,--experiment", o.experiment, "Experiment name (default: the problem name)" );
   app.add_option( "-o,--output", o.output, "Log file, - for stdout" )->capture_default_str();
   app.add_option( "--progress-interval", o.progress_interval, "Seconds between samples of progress properties" )->check( CLI::PositiveNumber )->capture_default_str();
   app.add_flag( "--no-simplify", o.no_simplify, "Do not simplify solutions (no 'simplified ...' run properties)" );
   app.add_flag( "-v,--verbose", o.verbose, "OMPL's informational messages and one line per run, on stderr" );
   app.add_flag( "-q,--quiet", o.quiet, "Only errors on stderr" );
   app.add_flag( "--list-problems", o.list_problems, "List the built-in problems and exit" );
   app.add_flag( "--list-planners", o.list_planners, "List the planners and exit" );
   app.add_option( "--list-params", o.list_params, "List the parameters of a planner (for --problem's kind) and exit" )->type_name( "SPEC" );
   app.add_flag( "--version", o.version, "Print the version and exit" );
   try {
      app.parse( argc, argv );
   }
   catch( const CLI::CallForHelp& ) {
      std::cout << app.help();
      return exit_ok;
   }
   catch( const CLI::ParseError& e ) {
      std::cerr << program << ": error: " << benchlog::cli::parse_error_message( app, e ) << "\nRun '" << program << " --help' for usage.\n";
      return exit_usage;
   }

   o.has_seed = app.count( "--seed" ) > 0;

   static stderr_output handler;  // OMPL may still log from static destructors
   ompl::msg::useOutputHandler( &handler );
   ompl::msg::setLogLevel( o.verbose ? ompl::msg::LOG_INFO : o.quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN );
   try {
      if( o.version ) {
         std::cout << program << ' ' << BENCHLOG_VERSION << " (OMPL " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.' << OMPL_PATCH_VERSION << ")\n";
         return exit_ok;
      }
      if( o.list_problems ) {
         list_problems( std::cout );
         return exit_ok;
      }
      if( o.list_planners ) {
         list_planners( std::cout );
         return exit_ok;
      }
      if( !o.list_params.empty() ) {
         const auto specs = parse_spec( o.problem );
         list_params( o.list_params, make_problem( specs.front() ), std::cout );
         return exit_ok;
      }
      return produce( o );
   }
   catch( const usage_error& e ) {
      std::cerr << program << ": error: " << e.what() << "\nRun '" << program << " --help' for usage.\n";
      return exit_usage;
   }
}

}  // namespace

}  // namespace benchlog::produce

int main( int argc, char** argv )
{
   return benchlog::produce::run( argc, argv );
}
