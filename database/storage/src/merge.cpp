// The threads of a merge: parsers run ahead on worker threads (bounded), the
// writer (merge_writer.hpp) takes the logs in the order given.
#include <algorithm>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "benchlog/storage.hpp"
#include "merge_writer.hpp"
#include "messages.hpp"

namespace benchlog::storage {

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

   detail::rows_pool pool;
   std::vector< std::unique_ptr< detail::channel > > channels;
   for( std::size_t k = 0; k < n; ++k ) {
      channels.push_back( std::make_unique< detail::channel >( options.queue_bytes, pool ) );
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
            detail::read_log( files[ k ], display( k ), merged_names.count( display( k ) ) > 0, *channels[ k ] );
         }
      } );
   }

   detail::merge_writer w( db, options );
   std::size_t k = 0;
   std::exception_ptr thrown;
   try {
      for( ; k < n; ++k ) {
         {
            std::lock_guard< std::mutex > lock( schedule );
            writer_at = k;
         }
         moved.notify_all();
         summary.logs[ k ] = w.write( *channels[ k ], display( k ), k, progress );
         if( w.stopped() ) {
            summary.interrupted = true;
            break;
         }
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
   catch( ... ) {
      // The progress callback's (a KeyboardInterrupt in Python): nothing of the open
      // transaction stays, and the parsers stop before it goes on.
      w.abandon();
      thrown = std::current_exception();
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
   if( thrown ) {
      std::rethrow_exception( thrown );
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
