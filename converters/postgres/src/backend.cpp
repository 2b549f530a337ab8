// The PostgreSQL implementation of storage::backend (see postgres.hpp for the
// design: a log is collected on the client and sent in one short transaction).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <unordered_set>

#include "benchlog/value.hpp"
#include "detail.hpp"
#include "spool.hpp"

namespace benchlog::postgres {

namespace {

using detail::result;
using params = std::vector< std::optional< std::string > >;

// ---------------------------------------------------------------------------
// The writer's SQL, read just enough to map its identifiers to the physical
// columns (SQLite compares names without case, PostgreSQL quoted names with it)
// and to recognise the inserts that go by COPY.

struct token {
   enum class kind { word, quoted, param, other } k = kind::other;
   std::string text;   // quoted: the name without quotes; others: as written
   int number = 0;     // param: its index
};

std::vector< token > tokenize( std::string_view sql )
{
   std::vector< token > out;
   std::size_t i = 0;
   while( i < sql.size() ) {
      const char c = sql[ i ];
      if( c == ' ' || c == '\n' || c == '\t' || c == '\r' ) {
         token t;
         t.text = " ";
         while( i < sql.size() && ( sql[ i ] == ' ' || sql[ i ] == '\n' || sql[ i ] == '\t' || sql[ i ] == '\r' ) ) {
            ++i;
         }
         out.push_back( std::move( t ) );
      }
      else if( c == '"' ) {
         token t;
         t.k = token::kind::quoted;
         ++i;
         while( i < sql.size() ) {
            if( sql[ i ] == '"' ) {
               if( i + 1 < sql.size() && sql[ i + 1 ] == '"' ) {
                  t.text += '"';
                  i += 2;
                  continue;
               }
               ++i;
               break;
            }
            t.text += sql[ i++ ];
         }
         out.push_back( std::move( t ) );
      }
      else if( c == '\'' ) {
         token t;
         t.text += sql[ i++ ];
         while( i < sql.size() ) {
            t.text += sql[ i ];
            if( sql[ i++ ] == '\'' ) {
               if( i < sql.size() && sql[ i ] == '\'' ) {
                  t.text += sql[ i++ ];
                  continue;
               }
               break;
            }
         }
         out.push_back( std::move( t ) );
      }
      else if( c == '$' && i + 1 < sql.size() && sql[ i + 1 ] >= '0' && sql[ i + 1 ] <= '9' ) {
         token t;
         t.k = token::kind::param;
         t.text += sql[ i++ ];
         while( i < sql.size() && sql[ i ] >= '0' && sql[ i ] <= '9' ) {
            t.number = t.number * 10 + ( sql[ i ] - '0' );
            t.text += sql[ i++ ];
         }
         out.push_back( std::move( t ) );
      }
      else if( ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || c == '_' ) {
         token t;
         t.k = token::kind::word;
         while( i < sql.size() && ( ( sql[ i ] >= 'a' && sql[ i ] <= 'z' ) || ( sql[ i ] >= 'A' && sql[ i ] <= 'Z' ) || ( sql[ i ] >= '0' && sql[ i ] <= '9' ) || sql[ i ] == '_' ) ) {
            t.text += sql[ i++ ];
         }
         out.push_back( std::move( t ) );
      }
      else {
         token t;
         t.text = std::string( 1, c );
         ++i;
         out.push_back( std::move( t ) );
      }
   }
   return out;
}

bool word_is( const token& t, std::string_view w ) noexcept
{
   return t.k == token::kind::word && detail::iequals( t.text, w );
}

std::optional< storage::table > table_of( std::string_view name ) noexcept
{
   for( const auto t : { storage::table::experiments, storage::table::planner_configs, storage::table::enums, storage::table::runs, storage::table::progress, storage::table::logs } ) {
      if( name == storage::table_name( t ) ) {
         return t;
      }
   }
   return std::nullopt;
}

struct analysis {
   std::string sql;   // with the physical names
   bool select = false;
   std::optional< storage::table > table;
   // INSERT INTO t (c1, ...) VALUES ($1, ...) [ON CONFLICT DO NOTHING]
   bool simple_insert = false;   // with `rows` rows of parameters
   std::size_t rows = 0;
   bool on_conflict_nothing = false;
   std::vector< std::string > columns;           // physical
   std::vector< std::string > logical_columns;   // as the writer named them
};

// ---------------------------------------------------------------------------
// Values.

struct slot {
   enum class kind : std::uint8_t { unset, null, integer, real, text } k = kind::unset;
   std::int64_t i = 0;
   double r = 0.0;
   std::string_view s;
};

enum class pg_kind : std::uint8_t { text, integer, real };

pg_kind kind_of( std::string_view pg_type ) noexcept
{
   if( pg_type == "bigint" || pg_type == "integer" || pg_type == "smallint" ) {
      return pg_kind::integer;
   }
   if( pg_type == "double precision" || pg_type == "real" ) {
      return pg_kind::real;
   }
   return pg_kind::text;
}

void refuse_nul( std::string_view s )
{
   if( std::memchr( s.data(), '\0', s.size() ) != nullptr ) {
      throw error( "a value contains a NUL character, which PostgreSQL text cannot hold", false );
   }
}

std::string_view real_text( double v, char ( &buffer )[ 32 ] ) noexcept
{
   if( std::isnan( v ) ) {
      return "NaN";
   }
   if( std::isinf( v ) ) {
      return v > 0 ? "Infinity" : "-Infinity";
   }
   return format_shortest( v, buffer );
}

// The text of a bound value for a column of kind k (nullopt: NULL).
std::optional< std::string > render( const slot& s, pg_kind k )
{
   switch( s.k ) {
      case slot::kind::unset:
      case slot::kind::null:
         return std::nullopt;
      case slot::kind::integer:
         return std::to_string( s.i );
      case slot::kind::real: {
         char buffer[ 32 ];
         return std::string( real_text( s.r, buffer ) );
      }
      case slot::kind::text:
         break;
   }
   refuse_nul( s.s );
   std::string normalized;
   if( k == pg_kind::real && detail::normalize_real( s.s, normalized ) ) {
      return normalized;
   }
   return std::string( s.s );
}

// COPY's text format: backslash escapes for the four characters that frame it.
void append_copy_text( std::string& out, std::string_view v )
{
   std::size_t from = 0;
   for( std::size_t i = 0; i < v.size(); ++i ) {
      const char c = v[ i ];
      const char* e = nullptr;
      switch( c ) {
         case '\\':
            e = "\\\\";
            break;
         case '\n':
            e = "\\n";
            break;
         case '\r':
            e = "\\r";
            break;
         case '\t':
            e = "\\t";
            break;
         case '\0':
            refuse_nul( v );
            break;
         default:
            continue;
      }
      out.append( v.data() + from, i - from );
      out += e;
      from = i + 1;
   }
   out.append( v.data() + from, v.size() - from );
}

void append_copy_value( std::string& out, const slot& s, pg_kind k )
{
   switch( s.k ) {
      case slot::kind::unset:
      case slot::kind::null:
         out += "\\N";
         return;
      case slot::kind::integer: {
         char buffer[ 24 ];
         const auto [ p, ec ] = std::to_chars( buffer, buffer + sizeof( buffer ), s.i );
         out.append( buffer, std::size_t( p - buffer ) );
         return;
      }
      case slot::kind::real: {
         char buffer[ 32 ];
         out += real_text( s.r, buffer );
         return;
      }
      case slot::kind::text:
         break;
   }
   std::string normalized;
   if( k == pg_kind::real && detail::normalize_real( s.s, normalized ) ) {
      out += normalized;
      return;
   }
   append_copy_text( out, s.s );
}

// The value SQLite's REAL affinity gives a time, for the (runid, time) key.
std::optional< double > time_key( const slot& s )
{
   switch( s.k ) {
      case slot::kind::integer:
         return double( s.i );
      case slot::kind::real:
         return s.r == 0.0 ? 0.0 : s.r;
      case slot::kind::text: {
         const std::string t( s.s );
         char* end = nullptr;
         const double v = std::strtod( t.c_str(), &end );
         if( t.empty() || end != t.c_str() + t.size() ) {
            return std::nullopt;
         }
         return v == 0.0 ? 0.0 : v;
      }
      default:
         return std::nullopt;
   }
}

struct progress_key {
   std::int64_t run;
   double time;
   bool operator==( const progress_key& o ) const noexcept { return run == o.run && std::memcmp( &time, &o.time, sizeof( time ) ) == 0; }
};

struct progress_key_hash {
   std::size_t operator()( const progress_key& k ) const noexcept
   {
      std::uint64_t bits = 0;
      std::memcpy( &bits, &k.time, sizeof( bits ) );
      return std::hash< std::uint64_t >()( bits * 0x9e3779b97f4a7c15ull ^ std::uint64_t( k.run ) );
   }
};

constexpr const char* lock_all_tables =
   "LOCK TABLE \"benchlog_logs\", \"plannerConfigs\", \"enums\", \"experiments\", \"runs\", \"progress\", \"benchlog_planner_uses\" IN ROW EXCLUSIVE MODE";

}  // namespace

// ---------------------------------------------------------------------------

struct backend::state {
   explicit state( connection& c ) : conn( c ) {}

   connection& conn;
   PGconn* pg() const noexcept { return conn.get(); }

   bool in_log = false;   // between begin() and commit() / rollback()
   bool pg_txn = false;   // the log's transaction is open on the server
   std::uint64_t generation = 0;   // one per log: copy groups belong to one

   std::map< storage::table, std::vector< column > > columns;

   struct sequence {
      std::string name;
      std::int64_t increment = 0;
      std::int64_t next = 0;
      std::int64_t end = 0;   // exclusive
   };
   std::map< storage::table, sequence > sequences;

   // The log in flight.
   std::int64_t experiment = 0;
   int position = 0;
   struct config {
      std::int64_t id;
      std::string name;
      std::string settings;
   };
   std::vector< config > new_configs;
   struct use {
      std::int64_t experiment;
      int position;
      std::int64_t planner;
   };
   std::vector< use > uses;
   struct new_column {
      storage::table table;
      std::string name;
      std::string declared_type;
   };
   std::vector< new_column > new_columns;   // added by this log: created with it
   struct pending {
      std::string sql;   // as the writer wrote it: resolved when sent
      params values;
      bool is_enum = false;
      std::string enum_name;
      std::int64_t enum_value = 0;
   };
   std::vector< pending > statements;
   struct copy_group {
      storage::table table;
      std::vector< std::string > columns;   // as the writer named them
      spool data;
   };
   std::vector< copy_group > copies;
   // Progress samples of the current run (a run's samples come together): a second
   // one at the same time is dropped.
   std::unordered_set< progress_key, progress_key_hash > progress_seen;
   std::int64_t progress_run = 0;
   std::optional< pending > logs_insert;

   void clear_log()
   {
      in_log = false;
      pg_txn = false;
      ++generation;
      experiment = 0;
      position = 0;
      if( !new_columns.empty() ) {
         columns.clear();   // forget the columns of a log that did not commit
      }
      new_columns.clear();
      new_configs.clear();
      uses.clear();
      statements.clear();
      copies.clear();
      progress_seen.clear();
      progress_run = 0;
      logs_insert.reset();
   }

   // Runs a statement at once. Outside the log's transaction a broken connection
   // (a restarted server) is opened again and the statement run once more.
   result run( const std::string& sql, const params& values, ExecStatusType expected )
   {
      try {
         return detail::exec_params( pg(), sql, values, expected );
      }
      catch( const error& ) {
         if( pg_txn || !conn.broken() || !conn.reconnect() ) {
            throw;
         }
      }
      return detail::exec_params( pg(), sql, values, expected );
   }

   std::vector< column >& columns_of( storage::table t )
   {
      auto it = columns.find( t );
      if( it == columns.end() ) {
         it = columns.emplace( t, postgres::table_columns( conn, t ) ).first;
      }
      return it->second;
   }

   void reload( storage::table t )
   {
      columns[ t ] = postgres::table_columns( conn, t );
   }

   const column* find_column( storage::table t, std::string_view name )
   {
      for( const auto& c : columns_of( t ) ) {
         if( detail::iequals( c.name, name ) ) {
            return &c;
         }
      }
      return nullptr;
   }

   pg_kind kind_of_physical( storage::table t, std::string_view pg_name )
   {
      for( const auto& c : columns_of( t ) ) {
         if( c.pg_name == pg_name ) {
            return kind_of( c.pg_type );
         }
      }
      return pg_kind::text;
   }

   analysis analyze( const std::string& sql )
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

   // The log's transaction: the hash first (a concurrent merge of the same log
   // waits here, then sees it), then planner configurations, enums (each sorted,
   // so that writers take keys in one order), the other rows, COPY. Returns the
   // rows the hash insert added (1 when there is none).
   std::int64_t flush()
   {
      for( int attempt = 1;; ++attempt ) {
         try {
            return flush_once();
         }
         catch( const error& e ) {
            PQclear( PQexec( pg(), "ROLLBACK" ) );
            pg_txn = false;
            const bool again = attempt < 4 && ( detail::retryable( e.sqlstate() ) || ( conn.broken() && conn.reconnect() ) );
            if( !again ) {
               throw;
            }
         }
      }
   }

   std::int64_t flush_once()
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

   // The log's new columns, first thing in its transaction: under the schema lock,
   // before any table lock, so that the exclusive lock of ALTER TABLE waits only
   // for writers that hold all theirs (no cycle); a column another writer added
   // meanwhile (in any spelling) is taken as it is. A log that does not commit
   // leaves no column behind, as in SQLite.
   void add_columns()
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

   void copy( const std::string& command, const spool& data )
   {
      {
         result r( PQexec( pg(), command.c_str() ) );
         detail::check( pg(), r, PGRES_COPY_IN, "while running: " + command );
      }
      const bool ok = data.replay( [ & ]( const char* bytes, std::size_t size ) { return PQputCopyData( pg(), bytes, int( size ) ) == 1; } );
      PQputCopyEnd( pg(), ok ? nullptr : "benchlog: sending failed" );
      result failed;
      while( PGresult* r = PQgetResult( pg() ) ) {
         if( PQresultStatus( r ) != PGRES_COMMAND_OK && failed.get() == nullptr ) {
            failed = result( r );
         }
         else {
            PQclear( r );
         }
      }
      if( failed.get() != nullptr ) {
         detail::check( pg(), failed, PGRES_COMMAND_OK, "while running: " + command );
      }
      if( !ok ) {
         detail::check( pg(), result(), PGRES_COMMAND_OK, "while sending: " + command );
      }
   }
};

namespace {

// A statement of the writer: bound values in slots, run according to the state.
class statement_base : public storage::statement {
public:
   explicit statement_base( backend::state& s ) : m_state( s ) {}

   void bind_null( int index ) override { at( index ).k = slot::kind::null; }
   void bind_int( int index, std::int64_t value ) override
   {
      auto& s = at( index );
      s.k = slot::kind::integer;
      s.i = value;
   }
   void bind_double( int index, double value ) override
   {
      auto& s = at( index );
      s.k = slot::kind::real;
      s.r = value;
   }
   void bind_text( int index, std::string_view value ) override
   {
      auto& s = at( index );
      s.k = slot::kind::text;
      s.s = value;
   }

protected:
   slot& at( int index )
   {
      if( index < 1 ) {
         throw error( "parameter index " + std::to_string( index ) + " out of range", false );
      }
      if( std::size_t( index ) > m_slots.size() ) {
         m_slots.resize( std::size_t( index ) );
      }
      return m_slots[ std::size_t( index - 1 ) ];
   }
   void clear_slots()
   {
      for( auto& s : m_slots ) {
         s = slot{};
      }
   }

   backend::state& m_state;
   std::vector< slot > m_slots;
};

class generic_statement : public statement_base {
public:
   generic_statement( backend::state& s, analysis a ) : statement_base( s ), m_a( std::move( a ) )
   {
      m_logs = m_a.table == storage::table::logs && !m_a.select;
      if( m_a.simple_insert ) {
         for( const auto& c : m_a.columns ) {
            m_kinds.push_back( m_state.kind_of_physical( *m_a.table, c ) );
         }
      }
   }

   bool step() override
   {
      if( m_done ) {
         ++m_row;
         return m_row < m_result.rows();
      }
      m_done = true;
      m_row = 0;
      params values;
      for( std::size_t i = 0; i < m_slots.size(); ++i ) {
         values.push_back( render( m_slots[ i ], m_kinds.empty() ? pg_kind::text : m_kinds[ i % m_kinds.size() ] ) );
      }
      if( m_state.in_log && !m_state.pg_txn && !m_a.select ) {
         backend::state::pending p;
         p.sql = m_a.sql;
         p.values = std::move( values );
         if( m_logs ) {
            m_state.logs_insert = std::move( p );
            m_affected = m_state.flush();
            return false;
         }
         if( m_a.table == storage::table::enums && m_a.simple_insert ) {
            p.is_enum = true;
            for( std::size_t i = 0; i < m_a.columns.size() && i < p.values.size(); ++i ) {
               if( m_a.columns[ i ] == "name" && p.values[ i ] ) {
                  p.enum_name = *p.values[ i ];
               }
               else if( m_a.columns[ i ] == "value" && p.values[ i ] ) {
                  p.enum_value = std::atoll( p.values[ i ]->c_str() );
               }
            }
         }
         m_state.statements.push_back( std::move( p ) );
         m_affected = 1;
         return false;
      }
      m_result = m_state.run( m_a.sql, values, m_a.select ? PGRES_TUPLES_OK : PGRES_COMMAND_OK );
      m_affected = m_result.affected();
      return m_result.rows() > 0;
   }
   std::int64_t affected_rows() override { return m_affected; }
   void reset() override
   {
      clear_slots();
      m_done = false;
      m_result = result();
      m_row = 0;
   }
   bool column_is_null( int index ) override { return m_result.null( m_row, index ); }
   std::int64_t column_int( int index ) override { return m_result.integer( m_row, index ); }
   std::string column_text( int index ) override { return std::string( m_result.text( m_row, index ) ); }

private:
   analysis m_a;
   bool m_logs = false;
   std::vector< pg_kind > m_kinds;
   bool m_done = false;
   result m_result;
   int m_row = 0;
   std::int64_t m_affected = 0;
};

// Inserts into runs and progress: rows collected as COPY text while a log is in
// flight; a second progress sample at the same (runid, time) is dropped here, as
// SQLite's primary key and the writer's ON CONFLICT DO NOTHING drop it.
class copy_statement : public statement_base {
public:
   copy_statement( backend::state& s, analysis a ) : statement_base( s ), m_a( std::move( a ) ), m_fallback( s, m_a )
   {
      bool has_runid = false;
      bool has_time = false;
      for( std::size_t i = 0; i < m_a.columns.size(); ++i ) {
         m_kinds.push_back( m_state.kind_of_physical( *m_a.table, m_a.columns[ i ] ) );
         if( m_a.columns[ i ] == "runid" ) {
            m_runid = i;
            has_runid = true;
         }
         else if( detail::iequals( m_a.columns[ i ], "time" ) ) {
            m_time = i;
            has_time = true;
         }
      }
      m_dedup = m_a.table == storage::table::progress && m_a.on_conflict_nothing && has_runid && has_time;
   }

   bool step() override
   {
      if( !m_state.in_log || m_state.pg_txn ) {
         for( std::size_t i = 0; i < m_slots.size(); ++i ) {
            copy_to_fallback( int( i + 1 ), m_slots[ i ] );
         }
         const bool row = m_fallback.step();
         m_affected = m_fallback.affected_rows();
         m_fallback.reset();
         return row;
      }
      const std::size_t width = m_kinds.size();
      m_slots.resize( width * m_a.rows );
      if( m_generation != m_state.generation || m_group >= m_state.copies.size() ) {
         m_state.copies.push_back( { *m_a.table, m_a.logical_columns, {} } );
         m_group = m_state.copies.size() - 1;
         m_generation = m_state.generation;
      }
      spool& data = m_state.copies[ m_group ].data;
      std::string& out = data.text();
      m_affected = 0;
      for( std::size_t r = 0; r < m_a.rows; ++r ) {
         const slot* row = m_slots.data() + r * width;
         if( m_dedup && row[ m_runid ].k == slot::kind::integer ) {
            if( row[ m_runid ].i != m_state.progress_run ) {
               m_state.progress_seen.clear();
               m_state.progress_run = row[ m_runid ].i;
            }
            if( const auto t = time_key( row[ m_time ] ) ) {
               if( !m_state.progress_seen.insert( progress_key{ row[ m_runid ].i, *t } ).second ) {
                  continue;
               }
            }
         }
         for( std::size_t i = 0; i < width; ++i ) {
            if( i > 0 ) {
               out += '\t';
            }
            append_copy_value( out, row[ i ], m_kinds[ i ] );
         }
         out += '\n';
         data.row_done();
         ++m_affected;
      }
      return false;
   }
   std::int64_t affected_rows() override { return m_affected; }
   void reset() override { clear_slots(); }
   bool column_is_null( int ) override { return true; }
   std::int64_t column_int( int ) override { return 0; }
   std::string column_text( int ) override { return {}; }

private:
   void copy_to_fallback( int index, const slot& s )
   {
      switch( s.k ) {
         case slot::kind::unset:
         case slot::kind::null:
            m_fallback.bind_null( index );
            break;
         case slot::kind::integer:
            m_fallback.bind_int( index, s.i );
            break;
         case slot::kind::real:
            m_fallback.bind_double( index, s.r );
            break;
         case slot::kind::text:
            m_fallback.bind_text( index, s.s );
            break;
      }
   }

   analysis m_a;
   generic_statement m_fallback;   // outside a log: one INSERT per row
   std::vector< pg_kind > m_kinds;
   std::size_t m_runid = 0;
   std::size_t m_time = 0;
   bool m_dedup = false;
   std::uint64_t m_generation = ~std::uint64_t( 0 );
   std::size_t m_group = 0;
   std::int64_t m_affected = 0;
};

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
         PQclear( PQexec( m->pg(), "ROLLBACK" ) );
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
      PQclear( PQexec( m->pg(), "ROLLBACK" ) );
   }
   m->clear_log();
}

std::unique_ptr< storage::statement > backend::prepare( const std::string& sql )
{
   analysis a = m->analyze( sql );
   if( a.simple_insert && ( a.table == storage::table::runs || a.table == storage::table::progress ) ) {
      return std::make_unique< copy_statement >( *m, std::move( a ) );
   }
   return std::make_unique< generic_statement >( *m, std::move( a ) );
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
         PQclear( PQexec( m->pg(), "ROLLBACK" ) );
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
   refuse_nul( key[ 0 ] );
   refuse_nul( key[ 1 ] );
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
      const auto numeric = []( const column* k ) { return k != nullptr && kind_of( k->pg_type ) != pg_kind::text; };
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
         PQclear( PQexec( c, "ROLLBACK" ) );
         const bool again = attempt < 3 && ( detail::retryable( e.sqlstate() ) || ( m->conn.broken() && m->conn.reconnect() ) );
         if( !again ) {
            throw;
         }
         c = m->pg();
      }
   }
}

}  // namespace benchlog::postgres
