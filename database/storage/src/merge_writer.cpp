// The writer of a merge: each log in its savepoint of a batch (merge_writer.hpp).
#include "merge_writer.hpp"

#include <algorithm>
#include <ctime>

namespace benchlog::storage::detail {

namespace {

std::string utc_now()
{
   const std::time_t now = std::time( nullptr );
   std::tm tm{};
   gmtime_r( &now, &tm );
   char text[ 32 ];
   std::strftime( text, sizeof( text ), "%Y-%m-%dT%H:%M:%SZ", &tm );
   return text;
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

}  // namespace

merge_writer::merge_writer( backend& db, const merge_options& options )
   : m_db( db ), m_options( options ), m_batches( db.savepoints() && options.commit_every != 1 ), m_rows( db )
{}

log_result merge_writer::write( channel& in, const std::string& file, std::size_t index, const progress_callback& progress )
{
   log_result r;
   r.file = file;
   m_skip = false;
   m_in_log = false;
   m_index = index;
   m_size = 0;
   message m;
   const auto stopping = [ this ] { return m_options.stop != nullptr && m_options.stop->load( std::memory_order_relaxed ); };
   try {
      while( !stopping() && in.pop( m ) ) {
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
            m_rows.planner( *p );
         }
         else if( auto* g = std::get_if< progress_message >( &m ) ) {
            m_rows.progress_header( *g );
         }
         else if( auto* rows = std::get_if< rows_message >( &m ) ) {
            if( rows->progress ) {
               m_rows.progress_rows( *rows, r );
            }
            else {
               m_rows.run_rows( *rows, r );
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
   if( stopping() ) {
      // Interrupted: this log adds nothing, the whole ones before it stay.
      in.cancel();
      while( in.pop( m ) ) {
      }
      abandon_log();
      r = log_result{};
      r.file = file;
      r.outcome = log_outcome::not_merged;
      m_stopped = true;
      return r;
   }
   if( m_in_transaction && due() ) {
      commit_batch();
   }
   return r;
}

void merge_writer::flush()
{
   if( m_in_transaction ) {
      commit_batch();
   }
}

void merge_writer::abandon() noexcept
{
   if( m_in_transaction ) {
      m_db.rollback();
      m_lost_from = std::min( m_lost_from, m_batch_first );
   }
   m_in_transaction = false;
   m_in_log = false;
}

void merge_writer::begin_log()
{
   if( !m_in_transaction ) {
      m_db.begin();
      m_in_transaction = true;
      m_batch_first = m_index;
      m_batch_merged = 0;
      m_batch_started = std::chrono::steady_clock::now();
      m_rows.begin_transaction();
   }
   if( m_batches ) {
      m_db.savepoint();
   }
   m_in_log = true;
   m_rows.begin_log();
}

void merge_writer::abandon_log()
{
   if( !m_in_log ) {
      return;
   }
   m_in_log = false;
   if( !m_batches ) {
      m_db.rollback();
      m_in_transaction = false;
      m_rows.forget_statements();
      return;
   }
   m_db.rollback_to_savepoint();
   m_rows.rolled_back_to_savepoint();
}

bool merge_writer::due() const
{
   return !m_batches || ( m_options.commit_every != 0 && m_batch_merged >= m_options.commit_every ) ||
          std::chrono::steady_clock::now() - m_batch_started >= std::chrono::milliseconds( m_options.commit_interval_ms );
}

void merge_writer::commit_batch()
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

bool merge_writer::known( const std::string& hash )
{
   statement& find = prepared_once( m_db, m_find_log, "SELECT 1 FROM \"benchlog_logs\" WHERE \"hash\" = " + m_db.placeholder( 1 ) );
   find.bind_text( 1, hash );
   const bool found = find.step();
   find.reset();
   return found;
}

void merge_writer::experiment( const experiment_message& x, log_result& r )
{
   begin_log();
   r.experiment_id = m_rows.experiment( x );
}

void merge_writer::finish( const end_message& e, log_result& r )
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
      statement& insert = prepared_once( m_db, m_insert_log, "INSERT INTO \"benchlog_logs\" (\"hash\", \"file\", \"merged_at\", \"experimentid\") VALUES (" + m_db.placeholder( 1 ) + ", " + m_db.placeholder( 2 ) + ", " + m_db.placeholder( 3 ) + ", " + m_db.placeholder( 4 ) + ") ON CONFLICT DO NOTHING" );
      insert.bind_text( 1, r.sha256 );
      insert.bind_text( 2, r.file );
      const std::string now = utc_now();
      insert.bind_text( 3, now );
      insert.bind_int( 4, m_rows.experiment_id() );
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

}  // namespace benchlog::storage::detail
