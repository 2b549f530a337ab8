// The PostgreSQL implementation of storage::backend (see postgres.hpp for the
// design: a log is collected on the client and sent in one short transaction,
// log_state.hpp; its statements in statements.cpp).
#include <algorithm>
#include <string>

#include "log_state.hpp"

namespace benchlog::postgres {

namespace {

// Declared types come from storage::safe_type(); refuse anything else all the same.
bool plain_type( const std::string& type )
{
   for( char c : type ) {
      if( !( ( c >= 'A' && c <= 'Z' ) || ( c >= 'a' && c <= 'z' ) || ( c >= '0' && c <= '9' ) || c == '(' || c == ')' ) ) {
         return false;
      }
   }
   return true;
}

}  // namespace

backend::backend( connection& c ) : m( std::make_unique< state >( c ) ) {}

backend::~backend()
{
   if( m->in_log ) {
      rollback();
   }
}

std::string backend::placeholder( int index ) const
{
   return "$" + std::to_string( index );
}

void backend::begin()
{
   if( m->in_log ) {
      throw error( "a transaction is already open", true );
   }
   m->clear_log();
   m->in_log = true;
}

void backend::commit()
{
   if( !m->in_log ) {
      return;
   }
   const bool anything = m->logs_insert || !m->statements.empty() || !m->copies.empty() || !m->new_configs.empty() || !m->uses.empty() || !m->new_columns.empty();
   if( !m->pg_txn && anything ) {
      m->flush();
   }
   for( int attempt = 1; m->pg_txn; ++attempt ) {
      try {
         detail::exec( m->pg(), "COMMIT" );
         m->pg_txn = false;
      }
      catch( const error& e ) {
         // Deferred foreign keys are checked here: a deadlock may show only now.
         detail::rollback( m->pg() );
         m->pg_txn = false;
         if( attempt >= 4 || !detail::retryable( e.sqlstate() ) ) {
            m->clear_log();
            throw;
         }
         m->flush();
      }
   }
   m->clear_log();
}

void backend::rollback() noexcept
{
   if( m->pg_txn ) {
      detail::rollback( m->pg() );
   }
   m->clear_log();
}

std::unique_ptr< storage::statement > backend::prepare( const std::string& sql )
{
   return detail::make_statement( *m, m->analyze( sql ) );
}

void backend::execute( const std::string& sql )
{
   m->run( m->analyze( sql ).sql, {}, PGRES_COMMAND_OK );
}

void backend::ensure_schema()
{
   try {
      create_schema( m->conn );
   }
   catch( const error& ) {
      if( !m->conn.broken() || !m->conn.reconnect() ) {
         throw;
      }
      create_schema( m->conn );
   }
   m->columns.clear();
}

std::vector< storage::column_info > backend::table_columns( storage::table t )
{
   m->reload( t );
   std::vector< storage::column_info > out;
   for( const auto& c : m->columns[ t ] ) {
      out.push_back( storage::column_info{ c.name, c.declared_type } );
   }
   return out;
}

void backend::add_column( storage::table t, const std::string& name, const std::string& declared_type )
{
   if( !plain_type( declared_type ) ) {
      throw error( "refusing the column type '" + declared_type + "'", false );
   }
   const std::string table = storage::quote_identifier( storage::table_name( t ) );
   const std::string pg_name = detail::pg_name_of( name );
   const auto change = [ & ] {
      // Another writer may have added it (or a spelling of it) since we looked.
      m->reload( t );
      if( m->find_column( t, name ) != nullptr ) {
         return;
      }
      detail::exec( m->pg(), "ALTER TABLE " + table + " ADD COLUMN " + storage::quote_identifier( pg_name ) + " " + pg_type_of( declared_type ) );
      detail::exec( m->pg(), "COMMENT ON COLUMN " + table + "." + storage::quote_identifier( pg_name ) + " IS " + detail::literal( m->pg(), detail::column_comment( declared_type, name, pg_name ) ) );
   };
   if( m->in_log && !m->pg_txn ) {
      // Created with the log's rows (state::add_columns); known from now on.
      if( m->find_column( t, name ) == nullptr ) {
         m->columns_of( t ).push_back( column{ name, declared_type, pg_name, pg_type_of( declared_type ) } );
         m->new_columns.push_back( { t, name, declared_type } );
      }
      return;
   }
   const std::string lock = "SELECT pg_advisory_xact_lock(" + std::to_string( detail::lock_class ) + ", " + std::to_string( detail::lock_schema ) + ")";
   if( m->pg_txn ) {
      detail::exec( m->pg(), lock, PGRES_TUPLES_OK );
      change();
      m->reload( t );
      return;
   }
   for( int attempt = 1;; ++attempt ) {
      try {
         detail::exec( m->pg(), "BEGIN" );
         detail::exec( m->pg(), lock, PGRES_TUPLES_OK );
         change();
         detail::exec( m->pg(), "COMMIT" );
         break;
      }
      catch( const error& e ) {
         detail::rollback( m->pg() );
         const bool again = attempt < 3 && ( detail::retryable( e.sqlstate() ) || ( m->conn.broken() && m->conn.reconnect() ) );
         if( !again ) {
            throw;
         }
      }
   }
   m->reload( t );
}

std::int64_t backend::next_id( storage::table t )
{
   auto& s = m->sequences[ t ];
   if( s.name.empty() ) {
      const auto r = m->run( "SELECT s.seqrelid::regclass::text, s.seqincrement FROM pg_sequence s WHERE s.seqrelid = pg_get_serial_sequence($1, 'id')::regclass", { storage::quote_identifier( storage::table_name( t ) ) }, PGRES_TUPLES_OK );
      if( r.rows() != 1 ) {
         throw error( std::string( "table " ) + storage::table_name( t ) + " has no id sequence", true );
      }
      s.name = std::string( r.text( 0, 0 ) );
      s.increment = std::max< std::int64_t >( 1, r.integer( 0, 1 ) );
   }
   if( s.next >= s.end ) {
      // nextval hands this process the ids [v, v + increment): no other writer gets them.
      const auto r = m->run( "SELECT nextval($1::regclass)", { s.name }, PGRES_TUPLES_OK );
      s.next = r.integer( 0, 0 );
      s.end = s.next + s.increment;
   }
   const std::int64_t id = s.next++;
   if( t == storage::table::experiments && m->in_log ) {
      m->experiment = id;
      m->position = 0;
   }
   return id;
}

std::int64_t backend::find_or_insert( storage::table t, const std::vector< std::string >& key_columns, const std::vector< std::string >& key )
{
   if( t != storage::table::planner_configs || key_columns.size() != 2 || key.size() != 2 || key_columns[ 0 ] != "name" || key_columns[ 1 ] != "settings" ) {
      return storage::backend::find_or_insert( t, key_columns, key );
   }
   detail::refuse_nul( key[ 0 ] );
   detail::refuse_nul( key[ 1 ] );
   std::int64_t id = 0;
   for( const auto& c : m->new_configs ) {
      if( c.name == key[ 0 ] && c.settings == key[ 1 ] ) {
         id = c.id;
      }
   }
   if( id == 0 ) {
      const auto r = m->run( "SELECT \"id\" FROM \"plannerConfigs\" WHERE md5(\"name\") = md5($1) AND md5(\"settings\") = md5($2) AND \"name\" = $1 AND \"settings\" = $2 ORDER BY \"id\" LIMIT 1", { key[ 0 ], key[ 1 ] }, PGRES_TUPLES_OK );
      if( r.rows() > 0 ) {
         id = r.integer( 0, 0 );
      }
   }
   if( id == 0 ) {
      id = next_id( t );
      if( m->in_log && !m->pg_txn ) {
         m->new_configs.push_back( { id, key[ 0 ], key[ 1 ] } );
      }
      else {
         m->run( "INSERT INTO \"plannerConfigs\" (\"id\", \"name\", \"settings\") VALUES ($1, $2, $3) ON CONFLICT (md5(\"name\"), md5(\"settings\")) DO NOTHING", { std::to_string( id ), key[ 0 ], key[ 1 ] }, PGRES_COMMAND_OK );
         const auto r = m->run( "SELECT \"id\" FROM \"plannerConfigs\" WHERE md5(\"name\") = md5($1) AND md5(\"settings\") = md5($2) AND \"name\" = $1 AND \"settings\" = $2", { key[ 0 ], key[ 1 ] }, PGRES_TUPLES_OK );
         id = r.rows() > 0 ? r.integer( 0, 0 ) : id;
      }
   }
   if( m->in_log && m->experiment != 0 ) {
      m->uses.push_back( { m->experiment, m->position++, id } );
   }
   return id;
}

void backend::update_views()
{
   PGconn* c = m->pg();
   const auto create = [ & ] {
      detail::exec( c, "SELECT pg_advisory_xact_lock(" + std::to_string( detail::lock_class ) + ", " + std::to_string( detail::lock_schema ) + ")", PGRES_TUPLES_OK );
      m->reload( storage::table::runs );
      const column* solved = m->find_column( storage::table::runs, "solved" );
      const column* time = m->find_column( storage::table::runs, "time" );
      const column* simplification = m->find_column( storage::table::runs, "simplification_time" );
      const column* total = m->find_column( storage::table::runs, "total_time" );
      const auto numeric = []( const column* k ) { return k != nullptr && detail::kind_of( k->pg_type ) != detail::pg_kind::text; };
      detail::exec( c, "DROP VIEW IF EXISTS \"bestPlannerConfigsPerExperiment\"; DROP VIEW IF EXISTS \"bestPlannerConfigs\"" );
      // The reference's choice of total_time; its bare columns of an aggregate
      // (SQLite takes them from the row of the MIN) become DISTINCT ON.
      std::string total_time;
      if( !numeric( time ) && numeric( total ) ) {
         total_time = "\"runs\"." + storage::quote_identifier( total->pg_name );
      }
      else if( numeric( time ) && numeric( simplification ) ) {
         total_time = "\"runs\"." + storage::quote_identifier( time->pg_name ) + " + \"runs\"." + storage::quote_identifier( simplification->pg_name );
      }
      else if( numeric( time ) ) {
         total_time = "\"runs\"." + storage::quote_identifier( time->pg_name );
      }
      if( !numeric( solved ) || total_time.empty() ) {
         return;   // SQLite would create views that fail when read; PostgreSQL refuses them
      }
      const std::string s0 = "SELECT \"runs\".\"plannerid\", \"plannerConfigs\".\"name\" AS \"plannerName\", \"runs\".\"experimentid\",\n"
                             "  \"runs\"." + storage::quote_identifier( solved->pg_name ) + " AS \"solved\", " + total_time + " AS \"total_time\"\n"
                             "  FROM \"plannerConfigs\" INNER JOIN \"runs\" ON \"plannerConfigs\".\"id\" = \"runs\".\"plannerid\"\n"
                             "  INNER JOIN \"experiments\" ON \"experiments\".\"id\" = \"runs\".\"experimentid\"";
      detail::exec( c, "CREATE VIEW \"bestPlannerConfigsPerExperiment\" AS\n"
                       "SELECT \"plannerid\", \"experimentid\", \"avg_solved\", \"avg_total_time\" FROM (\n"
                       " SELECT DISTINCT ON (\"plannerName\", \"experimentid\") \"plannerid\", \"plannerName\", \"experimentid\", \"avg_solved\", \"avg_total_time\" FROM (\n"
                       "  SELECT \"plannerid\", \"plannerName\", \"experimentid\", AVG(\"solved\") AS \"avg_solved\", AVG(\"total_time\") AS \"avg_total_time\"\n"
                       "  FROM (" + s0 + ") s0 GROUP BY \"plannerid\", \"plannerName\", \"experimentid\") s1\n"
                       " ORDER BY \"plannerName\", \"experimentid\", \"avg_solved\", \"plannerid\") s2\n"
                       "ORDER BY \"avg_solved\" DESC, \"avg_total_time\" ASC" );
      detail::exec( c, "CREATE VIEW \"bestPlannerConfigs\" AS\n"
                       "SELECT \"plannerid\", \"avg_solved\", \"avg_total_time\" FROM (\n"
                       " SELECT DISTINCT ON (\"plannerName\") \"plannerid\", \"plannerName\", \"avg_solved\", \"avg_total_time\" FROM (\n"
                       "  SELECT \"plannerid\", \"plannerName\", AVG(\"solved\") AS \"avg_solved\", AVG(\"total_time\") AS \"avg_total_time\"\n"
                       "  FROM (" + s0 + ") s0 GROUP BY \"plannerid\", \"plannerName\") s1\n"
                       " ORDER BY \"plannerName\", \"avg_solved\", \"plannerid\") s2\n"
                       "ORDER BY \"avg_solved\" DESC, \"avg_total_time\" ASC" );
   };
   for( int attempt = 1;; ++attempt ) {
      try {
         detail::exec( c, "BEGIN" );
         create();
         detail::exec( c, "COMMIT" );
         return;
      }
      catch( const error& e ) {
         detail::rollback( c );
         const bool again = attempt < 3 && ( detail::retryable( e.sqlstate() ) || ( m->conn.broken() && m->conn.reconnect() ) );
         if( !again ) {
            throw;
         }
         c = m->pg();
      }
   }
}

}  // namespace benchlog::postgres
