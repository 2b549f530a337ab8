// The rows of a merge (row_writer.hpp).
#include "row_writer.hpp"

#include <algorithm>
#include <utility>

namespace benchlog::storage::detail {

namespace {

void bind( statement& s, int index, const value& v )
{
   switch( v.k ) {
      case value::kind::null:
         s.bind_null( index );
         break;
      case value::kind::integer:
         s.bind_int( index, v.i );
         break;
      case value::kind::real:
         s.bind_double( index, v.r );
         break;
      case value::kind::text:
         s.bind_text( index, v.s );
         break;
   }
}

bound_value integer( std::int64_t i )
{
   bound_value v;
   v.k = bound_value::kind::integer;
   v.i = i;
   return v;
}

}  // namespace

statement& prepared_once( backend& db, std::unique_ptr< statement >& s, const std::string& sql )
{
   if( !s ) {
      s = db.prepare( sql );
   }
   return *s;
}

row_writer::row_writer( backend& db ) : m_db( db ) {}

void row_writer::begin_transaction()
{
   m_planners.clear();
   m_schema.load( m_db );
}

void row_writer::rolled_back_to_savepoint()
{
   // Columns and planner rows it added are gone again.
   m_planners.clear();
   m_schema.load( m_db );
   forget_statements();
}

void row_writer::forget_statements()
{
   if( m_log_added_columns ) {
      m_inserts.clear();
      m_insert_experiment.clear();
      m_insert = nullptr;
   }
   m_log_added_columns = false;
}

void row_writer::ensure_columns( table t, const std::vector< column_spec >& columns )
{
   m_schema.ensure( m_db, t, columns, m_integer_ok, m_log_added_columns );
}

std::int64_t row_writer::experiment( const experiment_message& x )
{
   // The reference adds the new experiment columns in sorted order.
   std::vector< column_spec > sorted = x.properties;
   std::stable_sort( sorted.begin(), sorted.end(), []( const column_spec& a, const column_spec& b ) { return a.name < b.name; } );
   ensure_columns( table::experiments, sorted );

   if( !x.enums.empty() ) {
      statement& insert = prepared_once( m_db, m_insert_enum, "INSERT INTO \"enums\" (\"name\", \"value\", \"description\") VALUES (" + m_db.placeholder( 1 ) + ", " + m_db.placeholder( 2 ) + ", " + m_db.placeholder( 3 ) + ") ON CONFLICT DO NOTHING" );
      for( const auto& e : x.enums ) {
         for( std::size_t j = 0; j < e.values.size(); ++j ) {
            insert.bind_text( 1, e.name );
            insert.bind_int( 2, std::int64_t( j ) );
            insert.bind_text( 3, e.values[ j ] );
            insert.step();
            insert.reset();
         }
      }
   }

   m_experiment = m_db.next_id( table::experiments );
   std::string key;
   for( const auto& f : x.fields ) {
      key += f.column;
      key += '\x1f';
   }
   auto it = m_insert_experiment.find( key );
   if( it == m_insert_experiment.end() ) {
      if( m_insert_experiment.size() >= 64 ) {
         m_insert_experiment.clear();
      }
      std::string columns = "\"id\"";
      std::string values = m_db.placeholder( 1 );
      for( std::size_t i = 0; i < x.fields.size(); ++i ) {
         columns += ", " + quote_identifier( x.fields[ i ].column );
         values += ", " + m_db.placeholder( int( i + 2 ) );
      }
      it = m_insert_experiment.emplace( key, m_db.prepare( "INSERT INTO \"experiments\" (" + columns + ") VALUES (" + values + ")" ) ).first;
   }
   statement& insert = *it->second;
   insert.bind_int( 1, m_experiment );
   for( std::size_t i = 0; i < x.fields.size(); ++i ) {
      bind( insert, int( i + 2 ), x.fields[ i ].v );
   }
   insert.step();
   insert.reset();
   return m_experiment;
}

row_writer::inserts& row_writer::insert_statements( table t, const std::vector< column_spec >& columns )
{
   std::string key = t == table::runs ? "r" : "p";
   for( const auto& c : columns ) {
      key += '\x1f';
      key += c.name;
   }
   auto it = m_inserts.find( key );
   if( it != m_inserts.end() ) {
      return it->second;
   }
   if( m_inserts.size() >= 64 ) {
      m_inserts.clear();
   }
   std::string names;
   const auto add = [ & ]( const std::string& column ) {
      names += names.empty() ? "" : ", ";
      names += quote_identifier( column );
   };
   int per_row = 0;
   if( t == table::runs ) {
      add( "id" );
      add( "experimentid" );
      add( "plannerid" );
      per_row = 3;
   }
   else {
      add( "runid" );
      per_row = 1;
   }
   for( const auto& c : columns ) {
      add( c.name );
      ++per_row;
   }
   const auto sql = [ & ]( std::size_t rows ) {
      std::string values;
      int n = 0;
      for( std::size_t r = 0; r < rows; ++r ) {
         values += r == 0 ? "(" : ", (";
         for( int k = 0; k < per_row; ++k ) {
            values += k == 0 ? "" : ", ";
            values += m_db.placeholder( ++n );
         }
         values += ")";
      }
      // Progress: a second sample at the same (runid, time) is dropped, as the reference does.
      return "INSERT INTO " + quote_identifier( table_name( t ) ) + " (" + names + ") VALUES " + values + ( t == table::progress ? " ON CONFLICT DO NOTHING" : "" );
   };
   inserts set;
   set.per_row = per_row;
   set.batch = std::max< std::size_t >( 1, std::min< std::size_t >( 64, std::size_t( 2000 / per_row ) ) );
   set.one = m_db.prepare( sql( 1 ) );
   if( set.batch > 1 ) {
      set.many = m_db.prepare( sql( set.batch ) );
   }
   return m_inserts.emplace( key, std::move( set ) ).first->second;
}

void row_writer::planner( const planner_message& p )
{
   // Logs of one batch mostly share their planner configurations.
   auto key = std::make_pair( p.name, p.settings );
   auto found = m_planners.find( key );
   if( found == m_planners.end() ) {
      found = m_planners.emplace( std::move( key ), m_db.find_or_insert( table::planner_configs, { "name", "settings" }, { p.name, p.settings } ) ).first;
   }
   m_planner = found->second;
   ensure_columns( table::runs, p.columns );
   m_insert = &insert_statements( table::runs, p.columns );
   m_keep = p.keep;
   m_run_ids.clear();
}

void row_writer::progress_header( const progress_message& p )
{
   ensure_columns( table::progress, p.columns );
   m_insert = &insert_statements( table::progress, p.columns );
   m_keep = p.keep;
}

void row_writer::fill_cells( bound_value* out, const rows_message& rows, std::size_t begin, std::size_t width )
{
   const std::size_t declared = m_keep.size();
   const std::size_t n = std::min( width, declared );
   for( std::size_t j = 0; j < n; ++j ) {
      const int place = m_keep[ j ];
      if( place < 0 ) {
         continue;
      }
      const cell& c = rows.cells[ begin + j ];
      bound_value& v = out[ place ];
      switch( c.k ) {
         case cell::kind::null:
            v.k = bound_value::kind::null;
            break;
         case cell::kind::text:
            v.k = bound_value::kind::text;
            v.s = std::string_view( rows.arena.data() + c.offset, c.size );
            break;
         case cell::kind::zero:
         case cell::kind::one:
            v.k = bound_value::kind::integer;
            v.i = c.k == cell::kind::one ? 1 : 0;
            break;
         case cell::kind::integer:
            if( m_integer_ok[ std::size_t( place ) ] ) {
               v.k = bound_value::kind::integer;
               v.i = c.i;
            }
            else {
               v.k = bound_value::kind::text;
               v.s = std::string_view( rows.arena.data() + c.offset, c.size );
            }
            break;
      }
   }
   for( std::size_t j = n; j < declared; ++j ) {
      if( m_keep[ j ] >= 0 ) {
         out[ m_keep[ j ] ].k = bound_value::kind::null;
      }
   }
}

void row_writer::run_rows( const rows_message& rows, log_result& r )
{
   inserts& set = *m_insert;
   const std::size_t per_row = std::size_t( set.per_row );
   std::size_t i = 0;
   std::size_t at = 0;
   while( i < rows.rows ) {
      const bool many = set.many && rows.rows - i >= set.batch;
      statement& s = many ? *set.many : *set.one;
      const std::size_t count = many ? set.batch : 1;
      m_values.resize( count * per_row );
      for( std::size_t k = 0; k < count; ++k, ++i ) {
         bound_value* row = m_values.data() + k * per_row;
         const std::int64_t id = m_db.next_id( table::runs );
         row[ 0 ] = integer( id );
         row[ 1 ] = integer( m_experiment );
         row[ 2 ] = integer( m_planner );
         fill_cells( row + 3, rows, at, rows.widths[ i ] );
         at += rows.widths[ i ];
         m_run_ids.push_back( id );
      }
      s.bind_values( 1, m_values.data(), count * per_row );
      s.step();
      s.reset();
   }
   r.runs += rows.rows;
}

void row_writer::progress_rows( const rows_message& rows, log_result& r )
{
   inserts& set = *m_insert;
   const std::size_t per_row = std::size_t( set.per_row );
   std::size_t i = 0;
   std::size_t at = 0;
   const auto known = [ & ]( std::size_t from, std::size_t count ) {
      for( std::size_t k = from; k < from + count; ++k ) {
         if( rows.run_index[ k ] >= m_run_ids.size() ) {
            return false;
         }
      }
      return true;
   };
   while( i < rows.rows ) {
      const bool many = set.many && rows.rows - i >= set.batch && known( i, set.batch );
      if( !many && rows.run_index[ i ] >= m_run_ids.size() ) {
         // More progress rows than runs: the log is rejected anyway.
         at += rows.widths[ i ];
         ++i;
         continue;
      }
      statement& s = many ? *set.many : *set.one;
      const std::size_t count = many ? set.batch : 1;
      m_values.resize( count * per_row );
      for( std::size_t k = 0; k < count; ++k, ++i ) {
         bound_value* row = m_values.data() + k * per_row;
         row[ 0 ] = integer( m_run_ids[ rows.run_index[ i ] ] );
         fill_cells( row + 1, rows, at, rows.widths[ i ] );
         at += rows.widths[ i ];
      }
      s.bind_values( 1, m_values.data(), count * per_row );
      s.step();
      const auto inserted = std::uint64_t( s.affected_rows() );
      r.progress_rows += inserted;
      r.progress_duplicates += count - inserted;
      s.reset();
   }
}

}  // namespace benchlog::storage::detail
