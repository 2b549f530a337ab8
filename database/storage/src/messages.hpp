// What a parser thread hands to the writer thread: a log turned into the rows of
// the database, with the reference's conventions and the fixes already applied
// (spec/database.md). The writer only adds columns, assigns ids and binds.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "benchlog/storage.hpp"
#include "benchlog/validator.hpp"

namespace benchlog::storage::detail {

// A value to bind. Log values are bound as text (the column's type converts
// them, as the reference's inserts do); integers only where a fix says so.
struct value {
   enum class kind : std::uint8_t { null, integer, real, text } k = kind::null;
   std::int64_t i = 0;
   double r = 0.0;
   std::string s;

   static value null() { return {}; }
   static value integer( std::int64_t v )
   {
      value x;
      x.k = kind::integer;
      x.i = v;
      return x;
   }
   static value real( double v )
   {
      value x;
      x.k = kind::real;
      x.r = v;
      return x;
   }
   static value text( std::string v )
   {
      value x;
      x.k = kind::text;
      x.s = std::move( v );
      return x;
   }
};

// A column a log needs: its name in the database and the declared type to give
// it when it does not exist yet.
struct column_spec {
   std::string name;
   std::string type;
};

struct field {
   std::string column;
   value v;
};

struct hash_message {
   std::string sha256;   // empty when the file cannot be read (the parser reports why)
   std::uint64_t size = 0;
};

struct experiment_message {
   std::vector< column_spec > properties;   // experiment property columns, added sorted by name
   std::vector< field > fields;             // the row: the 11 fixed columns, then the properties
   std::vector< enum_decl > enums;
};

struct planner_message {
   std::string name;
   std::string settings;
   std::vector< column_spec > columns;   // one per run property, in order
   std::vector< int > keep;              // per cell: its place among the distinct columns, -1 = dropped duplicate
};

struct progress_message {
   std::vector< column_spec > columns;
   std::vector< int > keep;
};

// A cell of a row: text in the arena, or NULL, or a boolean fixed to 0/1, or an
// integer in canonical form (its text is kept too: see writer::fill_cells).
struct cell {
   enum class kind : std::uint8_t { null, text, zero, one, integer } k = kind::null;
   std::uint32_t size = 0;
   std::size_t offset = 0;
   std::int64_t i = 0;
};

struct rows_message {
   bool progress = false;
   std::size_t rows = 0;
   std::vector< std::uint32_t > widths;      // cells per row
   std::vector< std::uint32_t > run_index;   // progress: the row's run within its planner
   std::vector< cell > cells;
   std::string arena;
   std::uint64_t end_byte = 0;               // how far into the log these rows reach
};

struct planner_end_message {};

struct end_message {
   validation_report report;
   bool parsed = false;
};

using message = std::variant< hash_message, experiment_message, planner_message, progress_message, rows_message, planner_end_message, end_message >;

// Thrown inside a parser thread when the writer no longer wants its log.
struct cancelled {};

// Row buffers shared by the logs of a merge: a buffer the writer is done with
// goes back to the parsers, so that its memory is reused, not allocated and
// faulted in again for each of many small logs.
class rows_pool {
public:
   void put( rows_message&& rows )
   {
      std::lock_guard< std::mutex > lock( m_mutex );
      if( m_spare.size() < 8 ) {
         m_spare.push_back( std::move( rows ) );
      }
   }
   bool take( rows_message& out )
   {
      std::lock_guard< std::mutex > lock( m_mutex );
      if( m_spare.empty() ) {
         return false;
      }
      out = std::move( m_spare.back() );
      m_spare.pop_back();
      return true;
   }

private:
   std::mutex m_mutex;
   std::vector< rows_message > m_spare;
};

// One log's messages, from its parser thread to the writer, bounded in bytes.
class channel {
public:
   channel( std::size_t capacity, rows_pool& pool ) : m_pool( pool ), m_capacity( capacity ) {}

   void push( message&& m, std::size_t bytes )
   {
      std::unique_lock< std::mutex > lock( m_mutex );
      m_space.wait( lock, [ & ] { return m_cancelled || m_bytes < m_capacity; } );
      if( m_cancelled ) {
         throw cancelled{};
      }
      m_queue.emplace_back( std::move( m ), bytes );
      m_bytes += bytes;
      m_ready.notify_one();
   }
   // The end message: never blocks, never throws.
   void close( message&& m )
   {
      std::lock_guard< std::mutex > lock( m_mutex );
      m_queue.emplace_back( std::move( m ), 0 );
      m_closed = true;
      m_ready.notify_one();
   }
   // False once the log's messages are all taken.
   bool pop( message& out )
   {
      std::unique_lock< std::mutex > lock( m_mutex );
      m_ready.wait( lock, [ & ] { return !m_queue.empty() || m_closed; } );
      if( m_queue.empty() ) {
         return false;
      }
      out = std::move( m_queue.front().first );
      m_bytes -= m_queue.front().second;
      m_queue.pop_front();
      m_space.notify_one();
      return true;
   }
   void cancel()
   {
      std::lock_guard< std::mutex > lock( m_mutex );
      m_cancelled = true;
      m_space.notify_all();
   }
   // Row buffers go back to the parsers (rows_pool).
   void recycle( rows_message&& rows ) { m_pool.put( std::move( rows ) ); }
   bool take_spare( rows_message& out ) { return m_pool.take( out ); }

private:
   std::mutex m_mutex;
   std::condition_variable m_ready;
   std::condition_variable m_space;
   std::deque< std::pair< message, std::size_t > > m_queue;
   rows_pool& m_pool;
   std::size_t m_bytes = 0;
   std::size_t m_capacity;
   bool m_closed = false;
   bool m_cancelled = false;
};

// Parses and validates one log on the calling thread and sends it down `out`,
// always ending with an end_message. The hash_message comes first when the log is
// read from standard input or `hash_first` (a log of that name was merged before:
// likely the same, skipped without parsing it), else last, computed while parsing.
void read_log( const std::string& path, const std::string& display_name, bool hash_first, channel& out );

}  // namespace benchlog::storage::detail
