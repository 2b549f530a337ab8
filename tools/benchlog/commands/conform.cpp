// benchlog conform [--strict | --fail-on IMPACT] [--format text|json] [-q] LOG...
//
// The verdict a planner library needs before it publishes logs: every diagnostic
// of the validator graded by what it breaks (impact in diagnostic.hpp), with its
// code (spec/errors.md) and its one-line fix. A log fails when it has an error or
// a warning at least as bad as the threshold: by default what breaks merging,
// with --strict also what Planner Arena misreads (docs/writer-api.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <optional>
#include <nlohmann/json.hpp>
#include <ostream>

#include "benchlog/validator.hpp"
#include "command.hpp"

namespace benchlog::cli {

namespace {

constexpr std::array< impact, 5 > impacts = { impact::invalid, impact::merge, impact::planner_arena, impact::reference, impact::style };

const char* impact_name( impact i ) noexcept
{
   switch( i ) {
      case impact::invalid:
         return "invalid";
      case impact::merge:
         return "merge";
      case impact::planner_arena:
         return "planner_arena";
      case impact::reference:
         return "reference";
      case impact::style:
         break;
   }
   return "style";
}

// What a diagnostic of each impact means for the publisher of the log.
const char* impact_meaning( impact i ) noexcept
{
   switch( i ) {
      case impact::invalid:
         return "not a valid log";
      case impact::merge:
         return "will not merge, or merges with loss";
      case impact::planner_arena:
         return "Planner Arena will misread the database";
      case impact::reference:
         return "ompl_benchmark_statistics fails on it or stores it wrongly";
      case impact::style:
         break;
   }
   return "harmless deviation from OMPL's layout";
}

std::optional< impact > impact_from_name( std::string name )
{
   std::replace( name.begin(), name.end(), '-', '_' );
   for( const impact i : impacts ) {
      if( name == impact_name( i ) ) {
         return i;
      }
   }
   return std::nullopt;
}

// Lower is worse (the enum runs from invalid to style).
bool at_least_as_bad( impact a, impact threshold ) noexcept
{
   return static_cast< int >( a ) <= static_cast< int >( threshold );
}

impact impact_of( const diagnostic& d ) noexcept
{
   return d.is_error() ? impact::invalid : info( d.id ).breaks;
}

struct verdict {
   validation_report report;
   std::array< std::size_t, impacts.size() > counts{};
   std::optional< impact > worst;
   bool pass = true;
   bool io_failure = false;
};

verdict judge( const std::string& file, impact threshold )
{
   validate_options options;
   options.max_diagnostics = 100000;
   verdict v;
   v.report = validate_file( file, options );
   for( const auto& d : v.report.diagnostics ) {
      if( d.level == severity::note ) {
         continue;
      }
      const impact i = impact_of( d );
      ++v.counts[ static_cast< std::size_t >( i ) ];
      if( !v.worst || static_cast< int >( i ) < static_cast< int >( *v.worst ) ) {
         v.worst = i;
      }
      v.io_failure = v.io_failure || d.id == code::io_error;
   }
   v.pass = !( v.worst && at_least_as_bad( *v.worst, threshold ) ) && v.report.errors == 0;
   // Diagnostics beyond the limit are not graded: a log with that many problems fails.
   v.pass = v.pass && v.report.dropped == 0;
   return v;
}

// Diagnostics worst first, in file order within one impact.
std::vector< const diagnostic* > by_impact( const validation_report& report )
{
   std::vector< const diagnostic* > sorted;
   for( const auto& d : report.diagnostics ) {
      sorted.push_back( &d );
   }
   std::stable_sort( sorted.begin(), sorted.end(), []( const diagnostic* a, const diagnostic* b ) { return static_cast< int >( impact_of( *a ) ) < static_cast< int >( impact_of( *b ) ); } );
   return sorted;
}

std::string counts_text( const verdict& v )
{
   std::string out;
   for( const impact i : impacts ) {
      out += out.empty() ? "" : ", ";
      out += impact_name( i );
      out += ' ';
      out += std::to_string( v.counts[ static_cast< std::size_t >( i ) ] );
   }
   return out;
}

void print_text( const verdict& v, bool quiet, std::ostream& out )
{
   const auto& r = v.report;
   if( !quiet ) {
      for( const diagnostic* d : by_impact( r ) ) {
         const impact i = impact_of( *d );
         out << format_text( *d ) << "  impact: " << impact_name( i ) << " (" << impact_meaning( i ) << ")\n"
             << "  fix: " << info( d->id ).fix << '\n';
      }
      if( r.dropped > 0 ) {
         out << r.file << ": note: " << count( r.dropped, "more diagnostic", "more diagnostics" ) << " not shown and not graded\n";
      }
   }
   out << r.file << ": " << ( v.pass ? "PASS" : "FAIL" );
   if( v.worst ) {
      out << ( v.pass ? " with warnings" : "" ) << " (worst: " << impact_name( *v.worst ) << ", " << impact_meaning( *v.worst ) << ')';
   }
   out << "; " << to_string( r.detected ) << ", " << count( r.planners, "planner", "planners" ) << ", " << count( r.runs, "run", "runs" ) << "; " << counts_text( v ) << '\n';
}

nlohmann::ordered_json to_json( const verdict& v )
{
   const auto& r = v.report;
   nlohmann::ordered_json counts = nlohmann::ordered_json::object();
   for( const impact i : impacts ) {
      counts[ impact_name( i ) ] = v.counts[ static_cast< std::size_t >( i ) ];
   }
   nlohmann::ordered_json diagnostics = nlohmann::ordered_json::array();
   for( const diagnostic* d : by_impact( r ) ) {
      const code_info& ci = info( d->id );
      diagnostics.push_back( { { "line", d->pos.line },
                               { "column", d->pos.column },
                               { "severity", severity_name( d->level ) },
                               { "code", ci.text },
                               { "impact", impact_name( impact_of( *d ) ) },
                               { "message", d->message },
                               { "summary", ci.summary },
                               { "fix", ci.fix } } );
   }
   return { { "file", r.file },
            { "verdict", v.pass ? "pass" : "fail" },
            { "worst", v.worst ? nlohmann::ordered_json( impact_name( *v.worst ) ) : nlohmann::ordered_json( nullptr ) },
            { "dialect", to_string( r.detected ) },
            { "planners", r.planners },
            { "runs", r.runs },
            { "errors", r.errors },
            { "warnings", r.warnings },
            { "dropped", r.dropped },
            { "impacts", counts },
            { "diagnostics", diagnostics } };
}

int run_conform( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Grade logs by what their problems break before you publish them: errors, then warnings that break "
                 "merging, Planner Arena, the reference script, or only style. A log fails on an error or a warning of "
                 "impact merge (with --strict: planner_arena) or worse.",
                 "benchlog conform" );
   std::vector< std::string > files;
   bool strict = false;
   bool quiet = false;
   std::string format = "text";
   std::string fail_on = "merge";
   app.add_option( "LOG", files, "log files ('-' for standard input)" )->required();
   auto* strict_flag = app.add_flag( "--strict", strict, "fail also on warnings that Planner Arena misreads (same as --fail-on planner_arena)" );
   app.add_option( "--fail-on", fail_on, "the mildest impact that fails a log: invalid, merge, planner_arena, reference or style" )->excludes( strict_flag );
   app.add_option( "--format", format, "output format" )->check( CLI::IsMember( { "text", "json" } ) );
   app.add_flag( "-q,--quiet", quiet, "print the verdict lines only (text format)" );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   const auto threshold = strict ? std::optional< impact >( impact::planner_arena ) : impact_from_name( fail_on );
   if( !threshold ) {
      err << "benchlog conform: error: unknown impact '" << fail_on << "' (use invalid, merge, planner_arena, reference or style)\n";
      return exit_usage;
   }

   std::size_t failed = 0;
   bool io_failure = false;
   nlohmann::ordered_json json_files = nlohmann::ordered_json::array();
   for( const auto& file : files ) {
      const verdict v = judge( file, *threshold );
      failed += v.pass ? 0 : 1;
      io_failure = io_failure || v.io_failure;
      if( format == "json" ) {
         json_files.push_back( to_json( v ) );
      }
      else {
         print_text( v, quiet, out );
      }
   }
   if( format == "json" ) {
      const nlohmann::ordered_json result = { { "pass", failed == 0 }, { "fail_on", impact_name( *threshold ) }, { "logs", files.size() }, { "failed", failed }, { "files", json_files } };
      out << result.dump( -1, ' ', false, nlohmann::json::error_handler_t::replace ) << '\n';
   }
   else if( files.size() > 1 ) {
      out << count( files.size(), "log", "logs" ) << ": " << files.size() - failed << " pass, " << failed << " fail (failing on " << impact_name( *threshold ) << " or worse)\n";
   }
   if( io_failure ) {
      return exit_io;
   }
   return failed == 0 ? exit_ok : exit_invalid;
}

}  // namespace

BENCHLOG_COMMAND( "conform", "grade logs by what their problems break (merge, Planner Arena, reference, style)", run_conform );

}  // namespace benchlog::cli
