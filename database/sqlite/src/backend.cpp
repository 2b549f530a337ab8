// The SQLite implementation of storage::backend.
#include <sqlite3.h>

#include <string>

#include "benchlog/sqlite.hpp"
#include "detail.hpp"

namespace benchlog::sqlite {

namespace {

class statement_impl : public storage::statement {
public:
   statement_impl( sqlite3* db, const std::string& sql ) : m_db( db )
   {
      const int rc = sqlite3_prepare_v3( db, sql.data(), int( sql.size() ), SQLITE_PREPARE_PERSISTENT, &m_stmt, nullptr );
      if( rc != SQLITE_OK ) {
         fail( db, rc, "while preparing: " + sql.substr( 0, 200 ) );
      }
   }
   ~statement_impl() override { sqlite3_finalize( m_stmt ); }

   void bind_null( int index ) override { check( sqlite3_bind_null( m_stmt, index ) ); }
   void bind_int( int index, std::int64_t value ) override { check( sqlite3_bind_int64( m_stmt, index, value ) ); }
   void bind_double( int index, double value ) override { check( sqlite3_bind_double( m_stmt, index, value ) ); }
   void bind_text( int index, std::string_view value ) override
   {
      // Static: the writer keeps the text alive until step() returns.
      check( sqlite3_bind_text( m_stmt, index, value.empty() ? "" : value.data(), int( value.size() ), SQLITE_STATIC ) );
   }
   void bind_values( int first, const storage::bound_value* values, std::size_t count ) override
   {
      int rc = SQLITE_OK;
      for( std::size_t k = 0; k < count && rc == SQLITE_OK; ++k ) {
         const storage::bound_value& v = values[ k ];
         const int index = first + int( k );
         switch( v.k ) {
            case storage::bound_value::kind::null:
               rc = sqlite3_bind_null( m_stmt, index );
               break;
            case storage::bound_value::kind::integer:
               rc = sqlite3_bind_int64( m_stmt, index, v.i );
               break;
            case storage::bound_value::kind::real:
               rc = sqlite3_bind_double( m_stmt, index, v.r );
               break;
            case storage::bound_value::kind::text:
               rc = sqlite3_bind_text( m_stmt, index, v.s.empty() ? "" : v.s.data(), int( v.s.size() ), SQLITE_STATIC );
               break;
         }
      }
      check( rc );
   }
   bool step() override
   {
      const int rc = sqlite3_step( m_stmt );
      if( rc == SQLITE_ROW ) {
         return true;
      }
      if( rc == SQLITE_DONE ) {
         return false;
      }
      const std::string doing = std::string( "while running: " ) + sqlite3_sql( m_stmt );
      sqlite3_reset( m_stmt );
      fail( m_db, rc, doing.substr( 0, 300 ) );
   }
   std::int64_t affected_rows() override { return sqlite3_changes64( m_db ); }
   void reset() override { sqlite3_reset( m_stmt ); }
   bool column_is_null( int index ) override { return sqlite3_column_type( m_stmt, index ) == SQLITE_NULL; }
   std::int64_t column_int( int index ) override { return sqlite3_column_int64( m_stmt, index ); }
   std::string column_text( int index ) override
   {
      const auto* p = sqlite3_column_text( m_stmt, index );
      return p == nullptr ? std::string() : std::string( reinterpret_cast< const char* >( p ), std::size_t( sqlite3_column_bytes( m_stmt, index ) ) );
   }

private:
   void check( int rc )
   {
      if( rc != SQLITE_OK ) {
         fail( m_db, rc, "while binding a value" );
      }
   }
   sqlite3* m_db;
   sqlite3_stmt* m_stmt = nullptr;
};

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

backend::backend( connection& c ) : m_db( c.get() ) {}

backend::~backend()
{
   if( m_in_transaction ) {
      rollback();
   }
}

// Anonymous parameters: "?NNN" costs SQLite a linear search per parameter when it
// prepares a statement, quadratic for the multi-row INSERTs. The writer numbers
// its parameters in order, so "?" is the same.
std::string backend::placeholder( int /*index*/ ) const
{
   return "?";
}

void backend::begin()
{
   // The writer inserts only rows whose parents it inserted or found in the same
   // transaction, and deletes nothing: checking the foreign keys would repeat
   // those lookups (a sixth of the writer's time). Off for the transaction only
   // (the pragma is a no-op inside one), on again after it.
   exec( m_db, "PRAGMA foreign_keys = OFF" );
   // IMMEDIATE takes the write lock now, waiting up to the busy timeout; a
   // deferred transaction would fail with SQLITE_BUSY at its first write.
   try {
      exec( m_db, "BEGIN IMMEDIATE" );
   }
   catch( ... ) {
      sqlite3_exec( m_db, "PRAGMA foreign_keys = ON", nullptr, nullptr, nullptr );
      throw;
   }
   m_in_transaction = true;
   m_next.clear();
}

void backend::commit()
{
   exec( m_db, "COMMIT" );
   m_in_transaction = false;
   m_next.clear();
   exec( m_db, "PRAGMA foreign_keys = ON" );
}

void backend::rollback() noexcept
{
   if( sqlite3_get_autocommit( m_db ) == 0 ) {
      sqlite3_exec( m_db, "ROLLBACK", nullptr, nullptr, nullptr );
   }
   m_in_transaction = false;
   m_next.clear();
   sqlite3_exec( m_db, "PRAGMA foreign_keys = ON", nullptr, nullptr, nullptr );
}

// One savepoint at a time: the writer nests none.
void backend::savepoint()
{
   exec( m_db, "SAVEPOINT benchlog_log" );
   m_next_at_savepoint = m_next;
}

void backend::release_savepoint()
{
   exec( m_db, "RELEASE benchlog_log" );
}

void backend::rollback_to_savepoint()
{
   // ROLLBACK TO keeps the savepoint open; RELEASE then ends it (nothing left to undo).
   exec( m_db, "ROLLBACK TO benchlog_log" );
   exec( m_db, "RELEASE benchlog_log" );
   m_next = m_next_at_savepoint;
}

std::unique_ptr< storage::statement > backend::prepare( const std::string& sql )
{
   return std::make_unique< statement_impl >( m_db, sql );
}

void backend::execute( const std::string& sql )
{
   exec( m_db, sql );
}

void backend::ensure_schema()
{
   create_schema( m_db );
}

std::vector< storage::column_info > backend::table_columns( storage::table t )
{
   std::vector< storage::column_info > out;
   statement s( m_db, "SELECT name, type FROM pragma_table_info(?1)" );
   s.bind( 1, storage::table_name( t ) );
   while( s.step() ) {
      out.push_back( storage::column_info{ s.text( 0 ), s.text( 1 ) } );
   }
   return out;
}

void backend::add_column( storage::table t, const std::string& column, const std::string& declared_type )
{
   if( !plain_type( declared_type ) ) {
      throw error( "refusing the column type '" + declared_type + "'", SQLITE_MISUSE );
   }
   std::string sql = "ALTER TABLE " + storage::quote_identifier( storage::table_name( t ) ) + " ADD COLUMN " + storage::quote_identifier( column );
   if( !declared_type.empty() ) {
      sql += ' ';
      sql += declared_type;
   }
   exec( m_db, sql );
}

std::int64_t backend::next_id( storage::table t )
{
   auto it = m_next.find( t );
   if( it == m_next.end() ) {
      // What AUTOINCREMENT would choose: above the largest id ever used and the
      // largest present. Inserting ids explicitly keeps sqlite_sequence current.
      const std::string name = storage::table_name( t );
      statement s( m_db, "SELECT max(coalesce((SELECT seq FROM sqlite_sequence WHERE name = ?1), 0), coalesce((SELECT max(id) FROM " + storage::quote_identifier( name ) + "), 0))" );
      s.bind( 1, name );
      s.step();
      it = m_next.emplace( t, s.int64( 0 ) + 1 ).first;
   }
   return it->second++;
}

void backend::update_views()
{
   begin();
   try {
      create_views( m_db );
      commit();
   }
   catch( ... ) {
      rollback();
      throw;
   }
}

bool backend::update_views_in_transaction()
{
   create_views( m_db );
   return true;
}

}  // namespace benchlog::sqlite
