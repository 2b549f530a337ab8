// benchlog info FILE... [--format text|json]: what a log or a database holds, its
// layout or dialect, and what `benchlog migrate` would do to a database.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <ostream>

#include "benchlog/migrate.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/postgres_tasks.hpp"
#include "benchlog/validator.hpp"
#include "command.hpp"

namespace benchlog::cli {

namespace {

using json = nlohmann::ordered_json;

// Collects what `info` shows of a log while the validator checks it (one pass).
class log_collector : public handler {
public:
   struct planner_info {
      std::string name;
      std::size_t runs = 0;
      std::size_t properties = 0;
      std::size_t progress_runs = 0;
   };

   void on_preamble( const preamble& pre, dialect /*detected*/ ) override
   {
      if( pre.library ) {
         version = pre.library->value + " " + ( pre.version ? pre.version->value : std::string() );
      }
      experiment = pre.experiment.value;
      hostname = pre.hostname.value;
      date = pre.date.value;
      for( const auto& p : pre.experiment_properties ) {
         experiment_properties.push_back( p.name + ( p.type.empty() ? "" : " " + p.type ) + " = " + p.value );
      }
   }
   void on_planner_begin( const planner_header& header ) override
   {
      planners.push_back( { header.name.value, 0, header.properties.size(), 0 } );
      for( const auto& p : header.properties ) {
         add( run_properties, p );
      }
   }
   void on_run( const run_view& ) override
   {
      ++planners.back().runs;
   }
   void on_progress_begin( const progress_header& header ) override
   {
      for( const auto& p : header.properties ) {
         add( progress_properties, p );
      }
   }
   void on_progress_run( const progress_run_view& ) override
   {
      ++planners.back().progress_runs;
   }

   std::string version;
   std::string experiment;
   std::string hostname;
   std::string date;
   std::vector< std::string > experiment_properties;
   std::vector< planner_info > planners;
   std::vector< std::string > run_properties;
   std::vector< std::string > progress_properties;

private:
   static void add( std::vector< std::string >& to, const property_decl& p )
   {
      const std::string text = p.name + ( p.type.empty() ? "" : " " + p.type );
      if( std::find( to.begin(), to.end(), text ) == to.end() ) {
         to.push_back( text );
      }
   }
};

// "  HEAD: a, b, c" wrapped to the terminal's width ($COLUMNS, default 100),
// continuation lines indented under the list.
std::string listed( const std::string& head, const std::vector< std::string >& items )
{
   if( items.empty() ) {
      return "  " + head + ": (none)\n";
   }
   return wrapped( "  " + head + ": ", items, terminal_width(), 4 );
}

// "name REAL", and PostgreSQL's type after it: "name REAL (double precision)".
std::vector< std::string > column_texts( const std::vector< storage::database_contents::column >& columns )
{
   std::vector< std::string > out;
   for( const auto& c : columns ) {
      out.push_back( c.name + ( c.declared_type.empty() ? "" : " " + c.declared_type ) + ( c.stored_type.empty() ? "" : " (" + c.stored_type + ")" ) );
   }
   return out;
}

// The part of a database's JSON object that SQLite and PostgreSQL share, added to `to`.
void add_contents( json& to, const storage::database_contents& s )
{
   json experiments = json::array();
   for( const auto& e : s.experiments ) {
      experiments.push_back( { { "id", e.id }, { "name", e.name }, { "version", e.version }, { "date", e.date }, { "runs", e.runs } } );
   }
   json planners = json::array();
   for( const auto& p : s.planners ) {
      planners.push_back( { { "id", p.id }, { "name", p.name }, { "runs", p.runs } } );
   }
   to[ "experiments" ] = std::move( experiments );
   to[ "planners" ] = std::move( planners );
   to[ "runs" ] = s.runs;
   to[ "progress" ] = s.progress;
   to[ "experiment_properties" ] = column_texts( s.experiment_properties );
   to[ "run_properties" ] = column_texts( s.run_properties );
   to[ "progress_properties" ] = column_texts( s.progress_properties );
}

// The text lines that SQLite and PostgreSQL share; `counts` follows the progress rows.
void print_contents( std::ostream& out, const storage::database_contents& s, const std::string& counts = {} )
{
   out << "  experiments: " << s.experiments.size() << '\n';
   for( const auto& e : s.experiments ) {
      out << "    " << e.id << " " << e.name << " (" << ( e.version.empty() ? "no version" : e.version ) << ", " << e.date << "): " << count( std::size_t( e.runs ), "run", "runs" ) << '\n';
   }
   out << "  planners: " << s.planners.size() << '\n';
   for( const auto& p : s.planners ) {
      out << "    " << p.id << " " << p.name << ": " << count( std::size_t( p.runs ), "run", "runs" ) << '\n';
   }
   out << "  runs: " << s.runs << ", progress rows: " << s.progress << counts << '\n'
       << listed( "experiment properties", column_texts( s.experiment_properties ) )
       << listed( "run properties (" + std::to_string( s.run_properties.size() ) + ")", column_texts( s.run_properties ) )
       << listed( "progress properties", column_texts( s.progress_properties ) );
}

int describe_log( const std::string& file, bool as_json, std::ostream& out, std::ostream& err )
{
   validator check( file );
   log_collector collected;
   tee_handler both( { &check, &collected } );
   const parse_result parsed = parse_file( file, both );
   const validation_report report = check.finish( parsed );
   const bool io_failure = !report.diagnostics.empty() && report.diagnostics.front().id == code::io_error;
   if( io_failure ) {
      err << format_text( report.diagnostics.front() );
      return exit_io;
   }
   std::size_t runs = 0;
   for( const auto& p : collected.planners ) {
      runs += p.runs;
   }
   if( as_json ) {
      json planners = json::array();
      for( const auto& p : collected.planners ) {
         planners.push_back( { { "name", p.name }, { "runs", p.runs }, { "properties", p.properties }, { "progress_runs", p.progress_runs } } );
      }
      out << json{ { "file", file }, { "kind", "log" }, { "dialect", to_string( report.detected ) }, { "valid", report.valid() }, { "errors", report.errors }, { "warnings", report.warnings },
                   { "version", collected.version }, { "experiment", collected.experiment }, { "hostname", collected.hostname }, { "date", collected.date },
                   { "experiment_properties", collected.experiment_properties }, { "planners", planners }, { "runs", runs },
                   { "run_properties", collected.run_properties }, { "progress_properties", collected.progress_properties } }
                 .dump()
          << '\n';
   }
   else {
      out << file << ": log, dialect " << to_string( report.detected ) << ", " << ( report.valid() ? "valid" : "invalid" ) << " (" << count( report.errors, "error", "errors" ) << ", " << count( report.warnings, "warning", "warnings" ) << ")\n";
      if( const diagnostic* first = report.first_error() ) {
         out << "  first error: " << format_text( *first );
      }
      out << "  experiment: " << collected.experiment << '\n'
          << "  version: " << ( collected.version.empty() ? "(no version line)" : collected.version ) << '\n'
          << "  host: " << collected.hostname << ", date: " << collected.date << '\n'
          << listed( "experiment properties", collected.experiment_properties )
          << "  planners: " << collected.planners.size() << '\n';
      for( const auto& p : collected.planners ) {
         out << "    " << p.name << ": " << count( p.runs, "run", "runs" ) << ( p.progress_runs > 0 ? ", progress for " + count( p.progress_runs, "run", "runs" ) : "" ) << '\n';
      }
      out << "  runs: " << runs << '\n'
          << listed( "run properties (" + std::to_string( collected.run_properties.size() ) + ")", collected.run_properties )
          << listed( "progress properties", collected.progress_properties );
   }
   return report.valid() ? exit_ok : exit_invalid;
}

int describe_database( const std::string& file, bool keep_all, bool as_json, std::ostream& out, std::ostream& err )
{
   namespace m = benchlog::migrate;
   m::options options;
   options.keep_all_experiments = keep_all;
   m::database_summary s;
   try {
      s = m::summarize_file( file, options );
   }
   catch( const m::error& e ) {
      err << "benchlog info: error: " << e.what() << '\n';
      return m::exit_code( e.error_kind() );
   }
   const bool known = s.layout.kind != m::layout::unknown && s.layout.kind != m::layout::benchlog_newer;
   if( as_json ) {
      json migrations = json::array();
      for( const auto& a : s.migrations ) {
         migrations.push_back( { { "step", a.step }, { "name", a.name }, { "applied_at", a.applied_at }, { "summary", a.summary } } );
      }
      json plan = json::array();
      for( const auto& step : s.plan.steps ) {
         plan.push_back( { { "step", step.number }, { "name", step.name }, { "changes", step.changes } } );
      }
      json o{ { "file", file }, { "kind", "database" }, { "layout", m::to_string( s.layout.kind ) }, { "description", m::describe( s.layout.kind ) },
              { "user_version", s.layout.user_version }, { "partially_migrated", s.layout.partially_migrated }, { "notes", s.layout.notes }, { "tables", s.tables } };
      add_contents( o, s );
      o[ "enums" ] = s.enums;
      o[ "migrations" ] = std::move( migrations );
      o[ "migrate" ] = std::move( plan );
      o[ "migrate_notes" ] = s.plan.notes;
      o[ "migrate_error" ] = s.plan_error;
      out << o.dump() << '\n';
      return known ? exit_ok : exit_invalid;
   }
   out << file << ": SQLite database, layout " << m::to_string( s.layout.kind ) << ( s.layout.partially_migrated ? " (partially migrated)" : "" ) << ", user_version " << s.layout.user_version << '\n'
       << wrapped_words( "  ", m::describe( s.layout.kind ), terminal_width(), 2 );
   for( const auto& n : s.layout.notes ) {
      out << wrapped_words( "  note: ", n, terminal_width(), 4 );
   }
   if( !known ) {
      out << listed( "tables", s.tables );
      return exit_invalid;
   }
   print_contents( out, s );
   out << listed( "enums", s.enums );
   if( !s.migrations.empty() ) {
      out << "  migrations applied:\n";
      for( const auto& a : s.migrations ) {
         out << "    step " << a.step << " (" << a.name << ") at " << a.applied_at << '\n';
      }
   }
   if( !s.plan_error.empty() ) {
      out << "  benchlog migrate would fail: " << s.plan_error << '\n';
   }
   else if( s.plan.steps.empty() ) {
      out << "  benchlog migrate: nothing to do\n";
   }
   else {
      out << "  benchlog migrate would apply:\n";
      for( const auto& step : s.plan.steps ) {
         out << "    step " << step.number << " (" << step.name << ")\n";
         for( const auto& c : step.changes ) {
            out << wrapped_words( "      ", c, terminal_width(), 8 );
         }
      }
   }
   for( const auto& n : s.plan.notes ) {
      out << wrapped_words( "  note: ", n, terminal_width(), 4 );
   }
   return exit_ok;
}

// info postgresql://... [--format json] (benchlog/postgres_tasks.hpp).
int describe_postgres( const std::string& database, bool as_json, std::ostream& out, std::ostream& err )
{
   storage::postgres_summary s;
   try {
      s = storage::summarize_postgres( database );
   }
   catch( const storage::postgres_unavailable& e ) {
      err << "benchlog info: error: " << e.what() << '\n';
      return exit_usage;
   }
   catch( const storage::database_error& e ) {
      err << "benchlog info: error: " << storage::shown_target( database ) << ": " << e.what() << '\n';
      return exit_io;
   }
   const int current = storage::postgres_current_layout();
   const bool known = s.layout > 0 && s.layout <= current;
   if( as_json ) {
      json o{ { "file", s.database }, { "kind", "postgresql" }, { "server_version", s.server_version }, { "layout", s.layout } };
      add_contents( o, s );
      o[ "logs" ] = s.logs;
      out << o.dump() << '\n';
      return known ? exit_ok : exit_invalid;
   }
   out << s.database << ": PostgreSQL " << s.server_version << " database, benchlog layout " << s.layout
       << ( s.layout == 0 ? " (no benchlog tables: benchlog merge or migrate creates them)" : s.layout > current ? " (newer than this benchlog)" : "" ) << '\n';
   if( !known ) {
      return exit_invalid;
   }
   print_contents( out, s, ", logs merged: " + std::to_string( s.logs ) );
   return exit_ok;
}

int run_info( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Describe logs and databases: dialect or layout, experiments, planners, runs, properties, and what `benchlog migrate` would do. "
                 "Exit codes: 0 described, 1 an invalid log or a database of an unknown or newer layout, 2 usage, 3 I/O failure.",
                 "benchlog info" );
   std::vector< std::string > files;
   std::string format = "text";
   bool keep = false;
   app.add_option( "FILE", files, "log or database files" )->required();
   app.add_option( "--format", format, "output format (json: one object per line)" )->check( CLI::IsMember( { "text", "json" } ) );
   app.add_flag( "--keep-all-experiments", keep, "describe migrate as with --keep-all-experiments" );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   int status = exit_ok;
   for( const auto& file : files ) {
      if( storage::is_postgres_target( file ) ) {
         status = std::max( status, describe_postgres( file, format == "json", out, err ) );
         continue;
      }
      const bool database = file != "-" && benchlog::migrate::is_sqlite_file( file );
      status = std::max( status, database ? describe_database( file, keep, format == "json", out, err ) : describe_log( file, format == "json", out, err ) );
   }
   return status;
}

}  // namespace

BENCHLOG_COMMAND( "info", "describe a log or a database: dialect or layout, contents, what migrate would do", run_info );

}  // namespace benchlog::cli
