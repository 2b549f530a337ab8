// A write buffer in front of an ostream: converters emit many small pieces,
// which an ostream handles one virtual call at a time.
#pragma once

#include <cstdint>
#include <cstring>
#include <ostream>
#include <string_view>
#include <utility>
#include <vector>

namespace benchlog::detail {

// Copies a short piece (a cell, a key) without a call: two overlapping moves.
inline char* copy_piece( char* to, const char* from, std::size_t n ) noexcept
{
   if( n > 16 && n <= 32 ) {
      char a[ 16 ];
      char b[ 16 ];
      std::memcpy( a, from, 16 );
      std::memcpy( b, from + n - 16, 16 );
      std::memcpy( to, a, 16 );
      std::memcpy( to + n - 16, b, 16 );
   }
   else if( n >= 8 && n <= 16 ) {
      std::uint64_t a;
      std::uint64_t b;
      std::memcpy( &a, from, 8 );
      std::memcpy( &b, from + n - 8, 8 );
      std::memcpy( to, &a, 8 );
      std::memcpy( to + n - 8, &b, 8 );
   }
   else if( n >= 4 && n < 8 ) {
      std::uint32_t a;
      std::uint32_t b;
      std::memcpy( &a, from, 4 );
      std::memcpy( &b, from + n - 4, 4 );
      std::memcpy( to, &a, 4 );
      std::memcpy( to + n - 4, &b, 4 );
   }
   else if( n > 0 && n < 4 ) {
      to[ 0 ] = from[ 0 ];
      to[ n / 2 ] = from[ n / 2 ];
      to[ n - 1 ] = from[ n - 1 ];
   }
   else if( n > 32 ) {
      std::memcpy( to, from, n );
   }
   return to + n;
}

inline char* copy_piece( char* to, std::string_view s ) noexcept
{
   return copy_piece( to, s.data(), s.size() );
}

// Copies n bytes in 16-byte moves: `from` must be readable, and `to` writable,
// up to n rounded up to 16 (the bytes written past n are overwritten next).
inline char* copy_over( char* to, const char* from, std::size_t n ) noexcept
{
   for( std::size_t k = 0; k < n; k += 16 ) {
      std::memcpy( to + k, from + k, 16 );
   }
   return to + n;
}

// Texts that copy_over may read whole: kept in one buffer with 16 bytes to spare.
class padded_texts {
public:
   void clear()
   {
      m_bytes.clear();
      m_spans.clear();
   }
   void add( std::string_view text )
   {
      m_spans.emplace_back( m_bytes.size(), text.size() );
      m_bytes.insert( m_bytes.end(), text.begin(), text.end() );
   }
   // Call after the last add(): the views stay valid until the next add().
   void seal() { m_bytes.resize( m_bytes.size() + 16 ); }
   std::size_t size() const noexcept { return m_spans.size(); }
   std::string_view operator[]( std::size_t k ) const noexcept { return std::string_view( m_bytes.data() + m_spans[ k ].first, m_spans[ k ].second ); }
   // For loops that store through a char* (which may alias any vector's
   // pointers, so the compiler reloads them): the bytes and (offset, size)s.
   const char* bytes() const noexcept { return m_bytes.data(); }
   const std::pair< std::size_t, std::size_t >* spans() const noexcept { return m_spans.data(); }

private:
   std::vector< char > m_bytes;
   std::vector< std::pair< std::size_t, std::size_t > > m_spans;
};

class output_buffer {
public:
   explicit output_buffer( std::ostream& out, std::size_t capacity = std::size_t( 1 ) << 18 ) : m_out( out ), m_data( capacity ) {}
   ~output_buffer() { drain(); }
   output_buffer( const output_buffer& ) = delete;
   output_buffer& operator=( const output_buffer& ) = delete;

   void put( char c )
   {
      if( m_used == m_data.size() ) {
         drain();
      }
      m_data[ m_used++ ] = c;
   }

   void put( std::string_view s )
   {
      if( s.size() > m_data.size() - m_used ) {
         drain();
         if( s.size() > m_data.size() ) {
            m_out.write( s.data(), std::streamsize( s.size() ) );
            return;
         }
      }
      std::memcpy( m_data.data() + m_used, s.data(), s.size() );
      m_used += s.size();
   }

   // Room for n more bytes written through cursor() and advance(): a row's
   // worst case is reserved once, then its pieces are copied without checks.
   void reserve( std::size_t n )
   {
      if( n > m_data.size() - m_used ) {
         drain();
         if( n > m_data.size() ) {
            m_data.resize( n );
         }
      }
   }
   char* cursor() noexcept { return m_data.data() + m_used; }
   void advance( char* to ) noexcept { m_used = std::size_t( to - m_data.data() ); }

   // Hands everything buffered to the stream.
   void drain()
   {
      if( m_used > 0 ) {
         m_out.write( m_data.data(), std::streamsize( m_used ) );
         m_used = 0;
      }
   }

private:
   std::ostream& m_out;
   std::vector< char > m_data;
   std::size_t m_used = 0;
};

}  // namespace benchlog::detail
