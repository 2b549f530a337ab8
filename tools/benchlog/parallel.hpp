// Work on many files with several threads, results in input order: `work(i)`
// runs on a pool of `jobs` threads (in any order), `emit(i, result)` on the
// calling thread in order 0, 1, 2, ... as soon as result i and all before it are
// done. Results wait in memory only until they are emitted.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace benchlog::cli {

// The default of -j: the number of cores (at least 1).
inline std::size_t default_jobs() noexcept
{
   return std::max( 1u, std::thread::hardware_concurrency() );
}

template< typename Result, typename Work, typename Emit >
void for_each_in_order( std::size_t count, std::size_t jobs, Work&& work, Emit&& emit )
{
   jobs = std::max< std::size_t >( 1, std::min( jobs, count ) );
   if( jobs == 1 ) {
      for( std::size_t i = 0; i < count; ++i ) {
         Result r = work( i );
         emit( i, r );
      }
      return;
   }
   std::vector< std::optional< Result > > done( count );
   std::mutex lock;
   std::condition_variable ready;
   std::atomic< std::size_t > next{ 0 };
   std::vector< std::thread > pool;
   for( std::size_t t = 0; t < jobs; ++t ) {
      pool.emplace_back( [ & ] {
         for( std::size_t i = next++; i < count; i = next++ ) {
            Result r = work( i );
            const std::lock_guard< std::mutex > hold( lock );
            done[ i ] = std::move( r );
            ready.notify_one();
         }
      } );
   }
   for( std::size_t i = 0; i < count; ++i ) {
      std::unique_lock< std::mutex > hold( lock );
      ready.wait( hold, [ & ] { return done[ i ].has_value(); } );
      Result r = std::move( *done[ i ] );
      done[ i ].reset();
      hold.unlock();
      emit( i, r );
   }
   for( auto& t : pool ) {
      t.join();
   }
}

}  // namespace benchlog::cli
