// The statements of the PostgreSQL back end: values bound into slots, then run
// as a query, kept for the log's transaction, or appended to its COPY text.
#include <cstdlib>

#include "log_state.hpp"

namespace benchlog::postgres::detail {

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
         else if( iequals( m_a.columns[ i ], "time" ) ) {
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

}  // namespace

std::unique_ptr< storage::statement > make_statement( backend::state& s, analysis a )
{
   if( a.simple_insert && ( a.table == storage::table::runs || a.table == storage::table::progress ) ) {
      return std::make_unique< copy_statement >( s, std::move( a ) );
   }
   return std::make_unique< generic_statement >( s, std::move( a ) );
}

}  // namespace benchlog::postgres::detail
