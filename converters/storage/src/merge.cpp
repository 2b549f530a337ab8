// The writer of a merge and the threads around it: parsers run ahead on worker
// threads (bounded), the writer takes the logs in the order given, each in a
// savepoint of a transaction that commits every few hundred logs or every second
// (one transaction per log for a back end without savepoints; spec/database.md,
// "Merging").
// Long because the batch, its savepoints and the worker threads share one state (what the
// open transaction holds, what a rolled-back log must undo); splitting it would expose it.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>
#include <map>
#include <set>
#include <thread>

#include "benchlog/storage.hpp"
#include "messages.hpp"

namespace benchlog::storage {

namespace {

using namespace detail;

bool iequals( std::string_view a, std::string_view b )
{
   return a.size() == b.size() && std::equal( a.begin(), a.end(), b.begin(), []( char x, char y ) {
             x = ( x >= 'A' && x <= 'Z' ) ? char( x + 32 ) : x;
             y = ( y >= 'A' && y <= 'Z' ) ? char( y + 32 ) : y;
             return x == y;
          } );
}

// SQLite's affinity rules (datatype3.html 3.1): BLOB when the type has none of
// INT, CHAR, CLOB, TEXT, REAL, FLOA, DOUB and contains BLOB, or is empty.
bool blob_affinity( std::string_view type )
{
   return safe_type( type ).empty();
}

std::string utc_now()
{
   const std::time_t now = std::time( nullptr );
   std::tm tm{};
   gmtime_r( &now, &tm );
   char text[ 32 ];
   std::strftime( text, sizeof( text ), "%Y-%m-%dT%H:%M:%SZ", &tm );
   return text;
}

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

diagnostic database_diagnostic( const std::string& file, const std::string& message )
{
   diagnostic d;
   d.level = severity::error;
   d.id = code::io_error;
   d.file = file;
   d.message = "the database refused the log: " + message;
   return d;
}

class writer {
public:
   writer( backend& db, const merge_options& options )
      : m_db( db ), m_options( options ), m_batches( db.savepoints() && options.commit_every != 1 )
   {}

   log_result write( channel& in, const std::string& file, std::size_t index, const progress_callback& progress )
   {
      log_result r;
      r.file = file;
      m_skip = false;
      m_in_log = false;
      m_index = index;
      m_size = 0;
      message m;
      try {
         while( in.pop( m ) ) {
            if( auto* h = std::get_if< hash_message >( &m ) ) {
               // First (then nothing is parsed for a duplicate) or after the rows.
               r.sha256 = h->sha256;
               m_size = h->size;
               if( !m_skip && !m_options.allow_duplicates && !r.sha256.empty() && known( r.sha256 ) ) {
                  abandon_log();
                  r.outcome = log_outcome::duplicate;
                  r.runs = 0;
                  r.progress_rows = 0;
                  r.progress_duplicates = 0;
                  r.experiment_id = 0;
                  m_skip = true;
                  in.cancel();
               }
            }
            else if( auto* e = std::get_if< end_message >( &m ) ) {
               finish( *e, r );
            }
            else if( m_skip ) {
               continue;
            }
            else if( auto* x = std::get_if< experiment_message >( &m ) ) {
               experiment( *x, r );
            }
            else if( auto* p = std::get_if< planner_message >( &m ) ) {
               planner( *p );
            }
            else if( auto* g = std::get_if< progress_message >( &m ) ) {
               progress_header( *g );
            }
            else if( auto* rows = std::get_if< rows_message >( &m ) ) {
               if( rows->progress ) {
                  progress_rows( *rows, r );
               }
               else {
                  run_rows( *rows, r );
               }
               if( progress ) {
                  progress( index, rows->end_byte, m_size );
               }
               in.recycle( std::move( *rows ) );
            }
         }
      }
      catch( const database_error& e ) {
         in.cancel();
         while( in.pop( m ) ) {
         }
         if( e.fatal() ) {
            abandon();
            throw;
         }
         // The log's data was refused: undo the log alone (a failure to do so is fatal).
         try {
            abandon_log();
         }
         catch( const database_error& ) {
            abandon();
            throw;
         }
         r.outcome = log_outcome::rejected;
         r.runs = 0;
         r.progress_rows = 0;
         r.diagnostics.insert( r.diagnostics.begin(), database_diagnostic( file, e.what() ) );
      }
      if( m_in_transaction && due() ) {
         commit_batch();
      }
      return r;
   }

   // Commits what is open (the end of the merge); throws database_error.
   void flush()
   {
      if( m_in_transaction ) {
         commit_batch();
      }
   }

   // Rolls back the open transaction: after a database failure.
   void abandon() noexcept
   {
      if( m_in_transaction ) {
         m_db.rollback();
         m_lost_from = std::min( m_lost_from, m_batch_first );
      }
      m_in_transaction = false;
      m_in_log = false;
   }

   // The first log of a transaction that abandon() rolled back (none: SIZE_MAX):
   // the logs from there on are not in the database, whatever write() said.
   std::size_t lost_from() const noexcept { return m_lost_from; }

   // The views could not be recreated in the transactions of the logs.
   bool views_after_merge() const noexcept { return m_views_after_merge; }

private:
   // A log starts: the transaction of its batch (opened for the first log), then
   // its own savepoint. What the writer knows of the schema is read once per
   // transaction: no other writer changes it while the write lock is held.
   void begin_log()
   {
      if( !m_in_transaction ) {
         m_db.begin();
         m_in_transaction = true;
         m_batch_first = m_index;
         m_batch_merged = 0;
         m_batch_started = std::chrono::steady_clock::now();
         m_planners.clear();
         load_columns();
      }
      if( m_batches ) {
         m_db.savepoint();
      }
      m_in_log = true;
      m_log_added_columns = false;
   }

   // The log adds nothing: its savepoint (or its transaction) is rolled back.
   void abandon_log()
   {
      if( !m_in_log ) {
         return;
      }
      m_in_log = false;
      if( !m_batches ) {
         m_db.rollback();
         m_in_transaction = false;
         forget_statements();
         return;
      }
      m_db.rollback_to_savepoint();
      // Columns and planner rows it added are gone again.
      m_planners.clear();
      load_columns();
      forget_statements();
   }

   // Statements prepared for columns of a log that did not commit (a column of
   // that name may come back with another type): prepared again when needed.
   void forget_statements()
   {
      if( m_log_added_columns ) {
         m_inserts.clear();
         m_insert_experiment.clear();
         m_insert = nullptr;
      }
      m_log_added_columns = false;
   }

   bool due() const
   {
      return !m_batches || ( m_options.commit_every != 0 && m_batch_merged >= m_options.commit_every ) ||
             std::chrono::steady_clock::now() - m_batch_started >= std::chrono::milliseconds( m_options.commit_interval_ms );
   }

   // Every batch that merged a log, not only one that adds run columns: the views
   // of a database made by an older tool may be missing or stale.
   void commit_batch()
   {
      if( m_batch_merged == 0 ) {
         // Every log of it was rolled back to its savepoint: nothing to write (and
         // the file stays byte for byte as it was).
         m_db.rollback();
         m_in_transaction = false;
         return;
      }
      if( m_options.views && !m_db.update_views_in_transaction() ) {
         m_views_after_merge = true;
      }
      m_db.commit();
      m_in_transaction = false;
   }

   // A statement the writer runs for every log, prepared once.
   statement& cached( std::unique_ptr< statement >& s, const std::string& sql )
   {
      if( !s ) {
         s = m_db.prepare( sql );
      }
      return *s;
   }

   bool known( const std::string& hash )
   {
      statement& find = cached( m_find_log, "SELECT 1 FROM \"benchlog_logs\" WHERE \"hash\" = " + m_db.placeholder( 1 ) );
      find.bind_text( 1, hash );
      const bool found = find.step();
      find.reset();
      return found;
   }

   void load_columns()
   {
      for( const table t : { table::experiments, table::runs, table::progress } ) {
         m_columns[ t ] = m_db.table_columns( t );
      }
   }

   const column_info* find_column( table t, std::string_view name ) const
   {
      const auto& columns = m_columns.at( t );
      const auto it = std::find_if( columns.begin(), columns.end(), [ & ]( const column_info& c ) { return iequals( c.name, name ); } );
      return it == columns.end() ? nullptr : &*it;
   }

   // Adds the missing columns. Then notes, per column, whether an integer may be
   // bound instead of its canonical text: the same stored value for every type
   // affinity but none (a column without a type keeps text as text).
   void ensure_columns( table t, const std::vector< column_spec >& columns )
   {
      m_integer_ok.clear();
      for( const auto& c : columns ) {
         const column_info* existing = find_column( t, c.name );
         if( existing == nullptr ) {
            m_db.add_column( t, c.name, c.type );
            m_log_added_columns = true;
            m_columns[ t ].push_back( column_info{ c.name, c.type } );
            existing = &m_columns[ t ].back();
         }
         m_integer_ok.push_back( !blob_affinity( existing->declared_type ) );
      }
   }

   void experiment( const experiment_message& x, log_result& r )
   {
      begin_log();
      // The reference adds the new experiment columns in sorted order.
      std::vector< column_spec > sorted = x.properties;
      std::stable_sort( sorted.begin(), sorted.end(), []( const column_spec& a, const column_spec& b ) { return a.name < b.name; } );
      ensure_columns( table::experiments, sorted );

      if( !x.enums.empty() ) {
         statement& insert = cached( m_insert_enum, "INSERT INTO \"enums\" (\"name\", \"value\", \"description\") VALUES (" + m_db.placeholder( 1 ) + ", " + m_db.placeholder( 2 ) + ", " + m_db.placeholder( 3 ) + ") ON CONFLICT DO NOTHING" );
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
      r.experiment_id = m_experiment;
   }

   // The INSERTs of one column set: one row, and many rows per execution (one
   // statement per batch keeps SQLite's per-statement work, such as the
   // AUTOINCREMENT bookkeeping in sqlite_sequence, off the per-row path).
   struct inserts {
      std::unique_ptr< statement > one;
      std::unique_ptr< statement > many;
      std::size_t batch = 1;
      int per_row = 0;
   };

   inserts& insert_statements( table t, const std::vector< column_spec >& columns )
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

   void planner( const planner_message& p )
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

   void progress_header( const progress_message& p )
   {
      ensure_columns( table::progress, p.columns );
      m_insert = &insert_statements( table::progress, p.columns );
      m_keep = p.keep;
   }

   // The values of one row's cells, each distinct column once, from `out` on.
   void fill_cells( bound_value* out, const rows_message& rows, std::size_t begin, std::size_t width )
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

   static bound_value integer( std::int64_t i )
   {
      bound_value v;
      v.k = bound_value::kind::integer;
      v.i = i;
      return v;
   }

   void run_rows( const rows_message& rows, log_result& r )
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

   void progress_rows( const rows_message& rows, log_result& r )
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

   void finish( const end_message& e, log_result& r )
   {
      r.warnings = e.report.warnings;
      if( const diagnostic* d = e.report.first_error() ) {
         r.diagnostics.push_back( *d );
      }
      for( const auto& d : e.report.diagnostics ) {
         if( d.id == code::comma_decimal ) {
            r.diagnostics.push_back( d );
         }
      }
      if( m_skip ) {
         return;
      }
      if( !e.parsed || !e.report.valid() || !m_in_log ) {
         abandon_log();
         r.outcome = log_outcome::rejected;
         r.runs = 0;
         r.progress_rows = 0;
         if( r.diagnostics.empty() || !r.diagnostics.front().is_error() ) {
            diagnostic d;
            d.id = code::io_error;
            d.file = r.file;
            d.message = "the log could not be read";
            r.diagnostics.insert( r.diagnostics.begin(), d );
         }
         return;
      }
      if( !r.sha256.empty() ) {
         statement& insert = cached( m_insert_log, "INSERT INTO \"benchlog_logs\" (\"hash\", \"file\", \"merged_at\", \"experimentid\") VALUES (" + m_db.placeholder( 1 ) + ", " + m_db.placeholder( 2 ) + ", " + m_db.placeholder( 3 ) + ", " + m_db.placeholder( 4 ) + ") ON CONFLICT DO NOTHING" );
         insert.bind_text( 1, r.sha256 );
         insert.bind_text( 2, r.file );
         const std::string now = utc_now();
         insert.bind_text( 3, now );
         insert.bind_int( 4, m_experiment );
         insert.step();
         const bool added = insert.affected_rows() != 0;
         insert.reset();
         if( !added && !m_options.allow_duplicates ) {
            // Another process merged the same log while this one was parsing it,
            // or it came earlier in this batch under another name.
            abandon_log();
            r.outcome = log_outcome::duplicate;
            r.runs = 0;
            r.progress_rows = 0;
            r.experiment_id = 0;
            return;
         }
      }
      if( m_batches ) {
         m_db.release_savepoint();
      }
      m_in_log = false;
      ++m_batch_merged;
      r.outcome = log_outcome::merged;
   }

   backend& m_db;
   const merge_options& m_options;
   std::map< table, std::vector< column_info > > m_columns;
   std::vector< bool > m_integer_ok;   // per distinct column of the current planner or progress block
   std::map< std::string, inserts > m_inserts;
   std::map< std::string, std::unique_ptr< statement > > m_insert_experiment;   // by column list
   std::unique_ptr< statement > m_find_log;
   std::unique_ptr< statement > m_insert_enum;
   std::unique_ptr< statement > m_insert_log;
   std::map< std::pair< std::string, std::string >, std::int64_t > m_planners;   // of this transaction
   const bool m_batches;           // logs in savepoints of a shared transaction
   bool m_skip = false;
   bool m_in_log = false;          // the current log's savepoint (or transaction) is open
   bool m_in_transaction = false;
   bool m_views_after_merge = false;
   bool m_log_added_columns = false;
   std::size_t m_lost_from = std::numeric_limits< std::size_t >::max();
   std::size_t m_index = 0;        // of the current log
   std::size_t m_batch_first = 0;  // the first log of the open transaction
   std::size_t m_batch_merged = 0; // logs merged in it
   std::chrono::steady_clock::time_point m_batch_started;
   std::uint64_t m_size = 0;
   std::int64_t m_experiment = 0;
   std::int64_t m_planner = 0;
   inserts* m_insert = nullptr;
   std::vector< int > m_keep;
   std::vector< std::int64_t > m_run_ids;
   std::vector< bound_value > m_values;
};

}  // namespace

const diagnostic* log_result::first_error() const noexcept
{
   for( const auto& d : diagnostics ) {
      if( d.is_error() ) {
         return &d;
      }
   }
   return nullptr;
}

merge_summary merge_logs( backend& db, const std::vector< std::string >& files, const merge_options& options, const progress_callback& progress )
{
   merge_summary summary;
   const std::size_t n = files.size();
   summary.logs.resize( n );
   if( n == 0 ) {
      return summary;
   }
   // By default one parser per core besides the writer's: the writer is the
   // slower side, more parsers would only take its core.
   unsigned jobs = options.jobs != 0 ? options.jobs : std::max( 2u, std::thread::hardware_concurrency() ) - 1;
   jobs = unsigned( std::min< std::size_t >( jobs, n ) );

   rows_pool pool;
   std::vector< std::unique_ptr< channel > > channels;
   for( std::size_t k = 0; k < n; ++k ) {
      channels.push_back( std::make_unique< channel >( options.queue_bytes, pool ) );
   }
   const auto display = [ & ]( std::size_t k ) { return files[ k ] == "-" ? std::string( "<stdin>" ) : files[ k ]; };

   // Logs of a name merged before are hashed before they are parsed, so that a
   // second `merge *.log` skips them at once; others are hashed while parsing.
   std::set< std::string > merged_names;
   try {
      auto names = db.prepare( "SELECT \"file\" FROM \"benchlog_logs\"" );
      while( names->step() ) {
         merged_names.insert( names->column_text( 0 ) );
      }
   }
   catch( const database_error& ) {
      // No benchlog_logs: nothing merged before.
   }

   // Parsers claim logs in order, at most `jobs` ahead of the writer, so that
   // memory stays bounded however many logs there are.
   std::mutex schedule;
   std::condition_variable moved;
   std::size_t writer_at = 0;
   std::size_t next = 0;
   bool stop = false;
   std::vector< std::thread > workers;
   for( unsigned t = 0; t < jobs; ++t ) {
      workers.emplace_back( [ & ] {
         for( ;; ) {
            std::size_t k = 0;
            {
               std::unique_lock< std::mutex > lock( schedule );
               moved.wait( lock, [ & ] { return stop || next >= n || next <= writer_at + jobs; } );
               if( stop || next >= n ) {
                  return;
               }
               k = next++;
            }
            read_log( files[ k ], display( k ), merged_names.count( display( k ) ) > 0, *channels[ k ] );
         }
      } );
   }

   writer w( db, options );
   std::size_t k = 0;
   try {
      for( ; k < n; ++k ) {
         {
            std::lock_guard< std::mutex > lock( schedule );
            writer_at = k;
         }
         moved.notify_all();
         summary.logs[ k ] = w.write( *channels[ k ], display( k ), k, progress );
      }
      w.flush();
   }
   catch( const database_error& e ) {
      // The open transaction is rolled back: its logs are not in the database.
      w.abandon();
      const std::size_t from = w.lost_from();
      for( std::size_t j = from; j < std::min( k, n ); ++j ) {
         if( summary.logs[ j ].outcome == log_outcome::merged ) {
            summary.logs[ j ] = log_result{};
            summary.logs[ j ].file = display( j );
            summary.logs[ j ].outcome = log_outcome::not_merged;
         }
      }
      summary.database_failed = true;
      summary.database_error = e.what();
   }
   {
      std::lock_guard< std::mutex > lock( schedule );
      stop = true;
   }
   moved.notify_all();
   for( std::size_t rest = k; rest < n; ++rest ) {
      channels[ rest ]->cancel();
      summary.logs[ rest ].file = display( rest );
      summary.logs[ rest ].outcome = log_outcome::not_merged;
   }
   for( auto& t : workers ) {
      t.join();
   }

   for( const auto& r : summary.logs ) {
      switch( r.outcome ) {
         case log_outcome::merged:
            ++summary.merged;
            summary.runs += r.runs;
            break;
         case log_outcome::duplicate:
            ++summary.duplicates;
            break;
         case log_outcome::rejected:
            ++summary.rejected;
            break;
         case log_outcome::not_merged:
            break;
      }
   }
   // (SQLite recreates the views in the transaction of each batch of logs.)
   if( !summary.database_failed && options.views && w.views_after_merge() ) {
      try {
         db.update_views();
      }
      catch( const database_error& e ) {
         summary.database_failed = true;
         summary.database_error = e.what();
      }
   }
   return summary;
}

}  // namespace benchlog::storage
