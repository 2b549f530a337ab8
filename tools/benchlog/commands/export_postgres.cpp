// benchlog export of a PostgreSQL database: --to sqlite -o FILE (benchlog/postgres_tasks.hpp).
#include "commands/export_postgres.hpp"

#include <ostream>

#include "benchlog/postgres_tasks.hpp"
#include "command.hpp"

namespace benchlog::cli {

int export_postgres( const std::string& database, const std::string& to, const std::string& output, const std::string& experiment, std::ostream& out, std::ostream& err )
{
   if( !storage::is_postgres_target( database ) || to != "sqlite" ) {
      err << "benchlog export: error: --to sqlite exports a PostgreSQL database (postgresql://..., pg:...), and a PostgreSQL database exports --to sqlite\n";
      return exit_usage;
   }
   try {
      const storage::postgres_export_result s = storage::export_postgres_to_sqlite( database, output, experiment );
      if( !experiment.empty() && s.experiments == 0 ) {
         err << "benchlog export: error: " << s.database << ": no experiment named '" << experiment << "'\n";
         return exit_invalid;
      }
      out << output << ": " << s.experiments << " experiments, " << s.planners << " planner configurations, " << s.runs << " runs, " << s.progress << " progress rows from " << s.database << '\n';
      return exit_ok;
   }
   catch( const storage::database_error& e ) {
      throw target_error( database, e );
   }
}

}  // namespace benchlog::cli
