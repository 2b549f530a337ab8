// The COPY text of a log in flight: in memory up to a bound, beyond it in an
// unlinked temporary file, so that a writer's memory stays flat however large the
// log is. The log's transaction opens only when the log is complete (short
// transactions, spec/database.md), and is retried after a deadlock or a lost
// connection, so the text is kept until commit and can be read again.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>

#include "detail.hpp"

namespace benchlog::postgres {

class spool {
public:
   static constexpr std::size_t memory_bound = std::size_t( 4 ) << 20;
   static constexpr std::size_t chunk = std::size_t( 1 ) << 20;

   spool() = default;
   spool( spool&& o ) noexcept : m_tail( std::move( o.m_tail ) ), m_fd( o.m_fd ), m_spilled( o.m_spilled ) { o.m_fd = -1; }
   spool& operator=( spool&& o ) noexcept
   {
      std::swap( m_tail, o.m_tail );
      std::swap( m_fd, o.m_fd );
      std::swap( m_spilled, o.m_spilled );
      return *this;
   }
   spool( const spool& ) = delete;
   spool& operator=( const spool& ) = delete;
   ~spool()
   {
      if( m_fd >= 0 ) {
         ::close( m_fd );
      }
   }

   // Append rows here, then call row_done().
   std::string& text() noexcept { return m_tail; }

   void row_done()
   {
      if( m_tail.size() >= memory_bound ) {
         spill();
      }
   }

   bool empty() const noexcept { return m_spilled == 0 && m_tail.empty(); }
   std::size_t size() const noexcept { return m_spilled + m_tail.size(); }

   // Calls send( data, size ) for the whole text from its start, in pieces of at
   // most `chunk` bytes, until send returns false; false then.
   template< typename Send >
   bool replay( Send&& send ) const
   {
      if( m_spilled > 0 ) {
         std::string piece( chunk, '\0' );
         for( std::size_t at = 0; at < m_spilled; ) {
            const auto n = ::pread( m_fd, piece.data(), std::min( chunk, m_spilled - at ), off_t( at ) );
            if( n < 0 && errno == EINTR ) {
               continue;
            }
            if( n <= 0 ) {
               throw error( std::string( "cannot read the spooled COPY data back: " ) + ( n < 0 ? std::strerror( errno ) : "unexpected end of file" ), true );
            }
            if( !send( piece.data(), std::size_t( n ) ) ) {
               return false;
            }
            at += std::size_t( n );
         }
      }
      for( std::size_t at = 0; at < m_tail.size(); at += chunk ) {
         if( !send( m_tail.data() + at, std::min( chunk, m_tail.size() - at ) ) ) {
            return false;
         }
      }
      return true;
   }

private:
   void spill()
   {
      if( m_fd < 0 ) {
         open_file();
      }
      for( std::size_t at = 0; at < m_tail.size(); ) {
         const auto n = ::pwrite( m_fd, m_tail.data() + at, m_tail.size() - at, off_t( m_spilled + at ) );
         if( n < 0 && errno == EINTR ) {
            continue;
         }
         if( n <= 0 ) {
            throw error( std::string( "cannot spool COPY data to a temporary file: " ) + std::strerror( n < 0 ? errno : ENOSPC ), true );
         }
         at += std::size_t( n );
      }
      m_spilled += m_tail.size();
      m_tail.clear();   // keeps its capacity: the bound is the memory used
   }

   void open_file()
   {
      const char* tmpdir = std::getenv( "TMPDIR" );
      std::string pattern = std::string( tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp" ) + "/benchlog-copy-XXXXXX";
      m_fd = ::mkstemp( pattern.data() );
      if( m_fd < 0 ) {
         throw error( "cannot create a temporary file in " + pattern.substr( 0, pattern.rfind( '/' ) ) + ": " + std::strerror( errno ), true );
      }
      ::unlink( pattern.c_str() );   // gone when closed, also after a crash
   }

   std::string m_tail;
   int m_fd = -1;
   std::size_t m_spilled = 0;   // bytes in the file
};

}  // namespace benchlog::postgres
