// The PostgreSQL side of merge, export, info and migrate (spec/database.md,
// "PostgreSQL"). A database argument names PostgreSQL when it is a libpq URI
// (postgresql://..., postgres://...) or "pg:" followed by libpq key=value settings
// (nothing after "pg:": the PG* environment variables alone). In a build without
// PostgreSQL (-DBENCHLOG_POSTGRESQL=OFF) such an argument is refused with exit code 2.
#pragma once

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "benchlog/backends.hpp"
#include "benchlog/storage.hpp"
#include "command.hpp"

#ifdef BENCHLOG_HAVE_POSTGRESQL
#include <nlohmann/json.hpp>

#include "benchlog/postgres.hpp"
#endif

namespace benchlog::cli {

inline bool postgres_target( std::string_view database ) noexcept
{
   return storage::is_postgres_target( database );
}

inline std::string postgres_shown( const std::string& database )
{
   return storage::shown_target( database );
}

inline int postgres_unavailable( std::string_view command, const std::string& database, std::ostream& err )
{
   err << "benchlog " << command << ": error: " << postgres_shown( database ) << ": this benchlog was built without PostgreSQL (libpq-dev missing or -DBENCHLOG_POSTGRESQL=OFF)\n";
   return exit_usage;
}

#ifdef BENCHLOG_HAVE_POSTGRESQL

// export DB --to sqlite -o FILE [--experiment NAME]
inline int export_postgres( const std::string& database, const std::string& to, const std::string& output, const std::string& experiment, std::ostream& out, std::ostream& err )
{
   if( !postgres_target( database ) || to != "sqlite" ) {
      err << "benchlog export: error: --to sqlite exports a PostgreSQL database (postgresql://..., pg:...), and a PostgreSQL database exports --to sqlite\n";
      return exit_usage;
   }
   try {
      postgres::connection c( database );
      postgres::export_options options;
      options.experiment = experiment;
      const auto s = postgres::export_to_sqlite( c, output, options );
      if( !experiment.empty() && s.experiments == 0 ) {
         err << "benchlog export: error: " << c.display() << ": no experiment named '" << experiment << "'\n";
         return exit_invalid;
      }
      out << output << ": " << s.experiments << " experiments, " << s.planners << " planner configurations, " << s.runs << " runs, " << s.progress << " progress rows from " << c.display() << '\n';
      return exit_ok;
   }
   catch( const storage::database_error& e ) {
      err << "benchlog export: error: " << postgres_shown( database ) << ": " << e.what() << '\n';
      return exit_io;
   }
}

// info postgresql://... [--format json]
inline int describe_postgres( const std::string& database, bool as_json, std::ostream& out, std::ostream& err )
{
   postgres::database_summary s;
   try {
      postgres::connection c( database );
      s = postgres::summarize( c );
   }
   catch( const storage::database_error& e ) {
      err << "benchlog info: error: " << postgres_shown( database ) << ": " << e.what() << '\n';
      return exit_io;
   }
   const auto texts = []( const std::vector< postgres::column >& columns ) {
      std::vector< std::string > t;
      for( const auto& c : columns ) {
         t.push_back( c.name + ( c.declared_type.empty() ? "" : " " + c.declared_type ) + " (" + c.pg_type + ")" );
      }
      return t;
   };
   const bool known = s.layout > 0 && s.layout <= postgres::current_layout_version;
   if( as_json ) {
      using json = nlohmann::ordered_json;
      json experiments = json::array();
      for( const auto& e : s.experiments ) {
         experiments.push_back( { { "id", e.id }, { "name", e.name }, { "version", e.version }, { "date", e.date }, { "runs", e.runs } } );
      }
      json planners = json::array();
      for( const auto& p : s.planners ) {
         planners.push_back( { { "id", p.id }, { "name", p.name }, { "runs", p.runs } } );
      }
      out << json{ { "file", s.database }, { "kind", "postgresql" }, { "server_version", s.server_version }, { "layout", s.layout }, { "experiments", experiments },
                   { "planners", planners }, { "runs", s.runs }, { "progress", s.progress }, { "logs", s.logs },
                   { "experiment_properties", texts( s.experiment_properties ) }, { "run_properties", texts( s.run_properties ) },
                   { "progress_properties", texts( s.progress_properties ) } }
                .dump()
          << '\n';
      return known ? exit_ok : exit_invalid;
   }
   const auto joined = []( const std::vector< std::string >& items ) {
      std::string o;
      for( const auto& i : items ) {
         o += ( o.empty() ? "" : ", " ) + i;
      }
      return o.empty() ? std::string( "(none)" ) : o;
   };
   out << s.database << ": PostgreSQL " << s.server_version << " database, benchlog layout " << s.layout
       << ( s.layout == 0 ? " (no benchlog tables: benchlog merge or migrate creates them)" : s.layout > postgres::current_layout_version ? " (newer than this benchlog)" : "" ) << '\n';
   if( !known ) {
      return exit_invalid;
   }
   out << "  experiments: " << s.experiments.size() << '\n';
   for( const auto& e : s.experiments ) {
      out << "    " << e.id << " " << e.name << " (" << ( e.version.empty() ? "no version" : e.version ) << ", " << e.date << "): " << e.runs << " runs\n";
   }
   out << "  planners: " << s.planners.size() << '\n';
   for( const auto& p : s.planners ) {
      out << "    " << p.id << " " << p.name << ": " << p.runs << " runs\n";
   }
   out << "  runs: " << s.runs << ", progress rows: " << s.progress << ", logs merged: " << s.logs << '\n'
       << "  experiment properties: " << joined( texts( s.experiment_properties ) ) << '\n'
       << "  run properties (" << s.run_properties.size() << "): " << joined( texts( s.run_properties ) ) << '\n'
       << "  progress properties: " << joined( texts( s.progress_properties ) ) << '\n';
   return exit_ok;
}

// migrate postgresql://... [--check]: creates the layout if it is missing.
inline int migrate_postgres( const std::string& database, bool check, bool quiet, std::ostream& out, std::ostream& err )
{
   try {
      postgres::connection c( database );
      const int before = postgres::layout_version( c );
      if( before > postgres::current_layout_version ) {
         err << "benchlog migrate: error: " << c.display() << ": benchlog layout " << before << " is newer than this benchlog's (" << postgres::current_layout_version << ")\n";
         return exit_invalid;
      }
      if( before == postgres::current_layout_version ) {
         if( !quiet ) {
            out << c.display() << ": nothing to do: already in the current layout (PostgreSQL layout " << before << ")\n";
         }
         return exit_ok;
      }
      if( check ) {
         if( !quiet ) {
            out << c.display() << ": would create the benchlog tables (PostgreSQL layout " << postgres::current_layout_version << ")\n";
         }
         return exit_invalid;
      }
      postgres::create_schema( c );
      if( !quiet ) {
         out << c.display() << ": created the benchlog tables (PostgreSQL layout " << postgres::current_layout_version << ")\n";
      }
      return exit_ok;
   }
   catch( const storage::database_error& e ) {
      err << "benchlog migrate: error: " << postgres_shown( database ) << ": " << e.what() << '\n';
      return exit_io;
   }
}

#else

inline int export_postgres( const std::string& database, const std::string&, const std::string&, const std::string&, std::ostream&, std::ostream& err )
{
   return postgres_unavailable( "export", database, err );
}
inline int describe_postgres( const std::string& database, bool, std::ostream&, std::ostream& err )
{
   return postgres_unavailable( "info", database, err );
}
inline int migrate_postgres( const std::string& database, bool, bool, std::ostream&, std::ostream& err )
{
   return postgres_unavailable( "migrate", database, err );
}

#endif

}  // namespace benchlog::cli
