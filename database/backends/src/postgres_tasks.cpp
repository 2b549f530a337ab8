#include "benchlog/postgres_tasks.hpp"

#ifdef BENCHLOG_HAVE_POSTGRESQL
#include "benchlog/postgres.hpp"
#endif

namespace benchlog::storage {

#ifdef BENCHLOG_HAVE_POSTGRESQL

int postgres_current_layout() noexcept
{
   return postgres::current_layout_version;
}

postgres_export_result export_postgres_to_sqlite( const std::string& target, const std::string& path, const std::string& experiment )
{
   postgres::connection c( target );
   postgres::export_options options;
   options.experiment = experiment;
   const postgres::export_summary s = postgres::export_to_sqlite( c, path, options );
   return { c.display(), s.experiments, s.planners, s.runs, s.progress };
}

postgres_summary summarize_postgres( const std::string& target )
{
   postgres::connection c( target );
   return postgres::summarize( c );
}

postgres_layout_change migrate_postgres( const std::string& target, bool check_only )
{
   postgres::connection c( target );
   postgres_layout_change r{ c.display(), postgres::layout_version( c ), postgres::current_layout_version, false };
   if( r.before < r.current && !check_only ) {
      postgres::create_schema( c );
      r.created = true;
   }
   return r;
}

#else

int postgres_current_layout() noexcept
{
   return 0;
}

postgres_export_result export_postgres_to_sqlite( const std::string& target, const std::string&, const std::string& )
{
   throw postgres_unavailable( target );
}

postgres_summary summarize_postgres( const std::string& target )
{
   throw postgres_unavailable( target );
}

postgres_layout_change migrate_postgres( const std::string& target, bool )
{
   throw postgres_unavailable( target );
}

#endif

}  // namespace benchlog::storage
