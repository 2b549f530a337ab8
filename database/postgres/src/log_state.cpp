// The log in flight of the PostgreSQL back end: the writer's SQL mapped to the
// physical columns, and the log's one transaction (log_state.hpp).
#include "log_state.hpp"

#include <algorithm>
#include <tuple>

namespace benchlog::postgres {

using namespace detail;

namespace {

constexpr const char* lock_all_tables =
   "LOCK TABLE \"benchlog_logs\", \"plannerConfigs\", \"enums\", \"experiments\", \"runs\", \"progress\", \"benchlog_planner_uses\" IN ROW EXCLUSIVE MODE";

}  // namespace

analysis backend::state::analyze( const std::string& sql )
{
   analysis a;
   auto tokens = tokenize( sql );
   const auto original = tokens;
   std::size_t first = 0;
   while( first < tokens.size() && tokens[ first ].k == token::kind::other && tokens[ first ].text == " " ) {
      ++first;
   }
   a.select = first < tokens.size() && ( word_is( tokens[ first ], "SELECT" ) || word_is( tokens[ first ], "WITH" ) );
   std::size_t table_token = tokens.size();
   for( std::size_t i = 0; i + 2 < tokens.size(); ++i ) {
      if( ( word_is( tokens[ i ], "INTO" ) || word_is( tokens[ i ], "FROM" ) ) && tokens[ i + 2 ].k == token::kind::quoted ) {
         a.table = table_of( tokens[ i + 2 ].text );
         table_token = i + 2;
         break;
      }
   }
   std::vector< std::size_t > column_tokens;
   for( std::size_t i = 0; i < tokens.size(); ++i ) {
      auto& t = tokens[ i ];
      if( t.k != token::kind::quoted || i == table_token || !a.table ) {
         continue;
      }
      if( i + 1 < tokens.size() && tokens[ i + 1 ].text == "." ) {
         continue;   // a qualifier
      }
      if( const column* c = find_column( *a.table, t.text ) ) {
         t.text = c->pg_name;
      }
      column_tokens.push_back( i );
   }
   for( const auto& t : tokens ) {
      a.sql += t.k == token::kind::quoted ? storage::quote_identifier( t.text ) : t.text;
   }

   // The shape of a simple insert, spaces left out.
   if( !a.table || a.select ) {
      return a;
   }
   std::vector< const token* > s;
   for( const auto& t : original ) {
      if( !( t.k == token::kind::other && t.text == " " ) ) {
         s.push_back( &t );
      }
   }
   std::size_t i = 0;
   const auto next_is = [ & ]( std::string_view text ) { return i < s.size() && s[ i ]->k == token::kind::other && s[ i ]->text == text; };
   if( !( s.size() > 4 && word_is( *s[ 0 ], "INSERT" ) && word_is( *s[ 1 ], "INTO" ) && s[ 2 ]->k == token::kind::quoted ) ) {
      return a;
   }
   i = 3;
   if( !next_is( "(" ) ) {
      return a;
   }
   ++i;
   std::vector< std::string > names;
   while( i < s.size() && s[ i ]->k == token::kind::quoted ) {
      names.push_back( s[ i ]->text );
      ++i;
      if( next_is( "," ) ) {
         ++i;
         continue;
      }
      break;
   }
   if( !next_is( ")" ) ) {
      return a;
   }
   ++i;
   if( !( i < s.size() && word_is( *s[ i ], "VALUES" ) ) ) {
      return a;
   }
   ++i;
   // One or more rows of parameters, numbered in order: ($1, $2), ($3, $4) ...
   int expected = 1;
   for( ;; ) {
      if( !next_is( "(" ) ) {
         return a;
      }
      ++i;
      const int row_start = expected;
      while( i < s.size() && s[ i ]->k == token::kind::param ) {
         if( s[ i ]->number != expected ) {
            return a;
         }
         ++expected;
         ++i;
         if( next_is( "," ) ) {
            ++i;
            continue;
         }
         break;
      }
      if( !next_is( ")" ) || std::size_t( expected - row_start ) != names.size() ) {
         return a;
      }
      ++i;
      ++a.rows;
      if( !next_is( "," ) ) {
         break;
      }
      ++i;
   }
   if( i + 3 < s.size() && word_is( *s[ i ], "ON" ) && word_is( *s[ i + 1 ], "CONFLICT" ) && word_is( *s[ i + 2 ], "DO" ) && word_is( *s[ i + 3 ], "NOTHING" ) ) {
      a.on_conflict_nothing = true;
      i += 4;
   }
   if( i != s.size() ) {
      return a;
   }
   a.simple_insert = true;
   for( const auto& n : names ) {
      const column* c = find_column( *a.table, n );
      a.columns.push_back( c != nullptr ? c->pg_name : n );
   }
   a.logical_columns = std::move( names );
   return a;
}

std::int64_t backend::state::flush()
{
   for( int attempt = 1;; ++attempt ) {
      try {
         return flush_once();
      }
      catch( const error& e ) {
         detail::rollback( pg() );
         pg_txn = false;
         const bool again = attempt < 4 && ( detail::retryable( e.sqlstate() ) || ( conn.broken() && conn.reconnect() ) );
         if( !again ) {
            throw;
         }
      }
   }
}

std::int64_t backend::state::flush_once()
{
   detail::exec( pg(), "BEGIN" );
   pg_txn = true;
   if( !new_columns.empty() ) {
      add_columns();
   }
   detail::exec( pg(), lock_all_tables );
   std::int64_t added = 1;
   if( logs_insert ) {
      added = detail::exec_params( pg(), analyze( logs_insert->sql ).sql, logs_insert->values, PGRES_COMMAND_OK ).affected();
      if( added == 0 ) {
         return 0;   // merged by another process: the writer rolls back
      }
   }
   // Planner configurations new to this log; one another writer added meanwhile wins.
   std::map< std::int64_t, std::int64_t > moved;
   std::vector< const config* > sorted;
   for( const auto& c : new_configs ) {
      sorted.push_back( &c );
   }
   std::sort( sorted.begin(), sorted.end(), []( const config* a, const config* b ) { return std::tie( a->name, a->settings ) < std::tie( b->name, b->settings ); } );
   for( const config* c : sorted ) {
      const auto r = detail::exec_params( pg(), "INSERT INTO \"plannerConfigs\" (\"id\", \"name\", \"settings\") VALUES ($1, $2, $3) ON CONFLICT (md5(\"name\"), md5(\"settings\")) DO NOTHING", { std::to_string( c->id ), c->name, c->settings }, PGRES_COMMAND_OK );
      if( r.affected() == 0 ) {
         const auto found = detail::exec_params( pg(), "SELECT \"id\" FROM \"plannerConfigs\" WHERE md5(\"name\") = md5($1) AND md5(\"settings\") = md5($2) AND \"name\" = $1 AND \"settings\" = $2", { c->name, c->settings } );
         if( found.rows() == 0 ) {
            throw error( "planner configuration '" + c->name + "' has the digest of another one", false );
         }
         moved[ c->id ] = found.integer( 0, 0 );
      }
   }
   std::vector< const pending* > order;
   for( const auto& p : statements ) {
      if( p.is_enum ) {
         order.push_back( &p );
      }
   }
   std::sort( order.begin(), order.end(), []( const pending* a, const pending* b ) { return std::tie( a->enum_name, a->enum_value ) < std::tie( b->enum_name, b->enum_value ); } );
   for( const auto& p : statements ) {
      if( !p.is_enum ) {
         order.push_back( &p );
      }
   }
   for( const pending* p : order ) {
      detail::exec_params( pg(), analyze( p->sql ).sql, p->values, PGRES_COMMAND_OK );
   }
   for( const auto& g : copies ) {
      std::string command = "COPY " + storage::quote_identifier( storage::table_name( g.table ) ) + " (";
      for( std::size_t i = 0; i < g.columns.size(); ++i ) {
         const column* c = find_column( g.table, g.columns[ i ] );
         command += ( i == 0 ? "" : ", " ) + storage::quote_identifier( c != nullptr ? c->pg_name : g.columns[ i ] );
      }
      copy( command + ") FROM STDIN", g.data );
   }
   if( !uses.empty() ) {
      spool data;
      for( const auto& u : uses ) {
         const auto to = moved.find( u.planner );
         data.text() += std::to_string( u.experiment ) + '\t' + std::to_string( u.position ) + '\t' + std::to_string( to == moved.end() ? u.planner : to->second ) + '\n';
      }
      copy( "COPY \"benchlog_planner_uses\" (\"experimentid\", \"position\", \"plannerid\") FROM STDIN", data );
   }
   for( const auto& [ from, to ] : moved ) {
      // The reserved id is this log's alone: only its runs carry it.
      detail::exec_params( pg(), "UPDATE \"runs\" SET \"plannerid\" = $1 WHERE \"plannerid\" = $2", { std::to_string( to ), std::to_string( from ) }, PGRES_COMMAND_OK );
   }
   return added;
}

void backend::state::add_columns()
{
   // Most often another writer has added them meanwhile (logs of one campaign have
   // the same columns): then there is nothing to wait for. Columns are never
   // dropped, so one seen now is there at commit.
   bool missing = false;
   for( const auto t : { storage::table::experiments, storage::table::runs, storage::table::progress } ) {
      bool reloaded = false;
      for( const auto& n : new_columns ) {
         if( n.table == t && !missing ) {
            if( !reloaded ) {
               reload( t );
               reloaded = true;
            }
            missing = find_column( t, n.name ) == nullptr;
         }
      }
   }
   if( !missing ) {
      return;
   }
   detail::exec( pg(), "SELECT pg_advisory_xact_lock(" + std::to_string( detail::lock_class ) + ", " + std::to_string( detail::lock_schema ) + ")", PGRES_TUPLES_OK );
   for( const auto t : { storage::table::experiments, storage::table::runs, storage::table::progress } ) {
      bool reloaded = false;
      for( const auto& n : new_columns ) {
         if( n.table != t ) {
            continue;
         }
         if( !reloaded ) {
            reload( t );
            reloaded = true;
         }
         if( find_column( t, n.name ) != nullptr ) {
            continue;
         }
         const std::string table = storage::quote_identifier( storage::table_name( t ) );
         const std::string pg_name = detail::pg_name_of( n.name );
         detail::exec( pg(), "ALTER TABLE " + table + " ADD COLUMN " + storage::quote_identifier( pg_name ) + " " + pg_type_of( n.declared_type ) );
         detail::exec( pg(), "COMMENT ON COLUMN " + table + "." + storage::quote_identifier( pg_name ) + " IS " + detail::literal( pg(), detail::column_comment( n.declared_type, n.name, pg_name ) ) );
         columns[ t ].push_back( column{ n.name, n.declared_type, pg_name, pg_type_of( n.declared_type ) } );
      }
   }
}

void backend::state::copy( const std::string& command, const spool& data )
{
   const std::string doing = "while running: " + command;
   detail::exec( pg(), command, PGRES_COPY_IN );
   const bool ok = data.replay( [ & ]( const char* bytes, std::size_t size ) { return detail::put_copy( pg(), bytes, size, doing ); } );
   detail::end_copy( pg(), ok ? nullptr : "benchlog: sending failed", doing );
   result failed;
   while( PGresult* r = detail::next_result( pg(), doing ) ) {
      if( PQresultStatus( r ) != PGRES_COMMAND_OK && failed.get() == nullptr ) {
         failed = result( r );
      }
      else {
         PQclear( r );
      }
   }
   if( failed.get() != nullptr ) {
      detail::check( pg(), failed, PGRES_COMMAND_OK, doing );
   }
   if( !ok ) {
      detail::check( pg(), result(), PGRES_COMMAND_OK, "while sending: " + command );
   }
}

}  // namespace benchlog::postgres
