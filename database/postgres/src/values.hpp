// Values bound to the PostgreSQL back end's statements and how they are sent:
// as query parameters or as COPY text, in the form PostgreSQL reads back into
// the value SQLite would store.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace benchlog::postgres::detail {

using params = std::vector< std::optional< std::string > >;

struct slot {
   enum class kind : std::uint8_t { unset, null, integer, real, text } k = kind::unset;
   std::int64_t i = 0;
   double r = 0.0;
   std::string_view s;
};

enum class pg_kind : std::uint8_t { text, integer, real };

// The kind of a PostgreSQL type name (information_schema's data_type).
pg_kind kind_of( std::string_view pg_type ) noexcept;
// Throws a (non-fatal) error for text with a NUL byte.
void refuse_nul( std::string_view s );
// The text of a bound value for a column of kind k (nullopt: NULL).
std::optional< std::string > render( const slot& s, pg_kind k );
// Appends the value in COPY's text format.
void append_copy_value( std::string& out, const slot& s, pg_kind k );
// The value SQLite's REAL affinity gives a time, for the (runid, time) key.
std::optional< double > time_key( const slot& s );

struct progress_key {
   std::int64_t run;
   double time;
   bool operator==( const progress_key& o ) const noexcept { return run == o.run && std::memcmp( &time, &o.time, sizeof( time ) ) == 0; }
};

struct progress_key_hash {
   std::size_t operator()( const progress_key& k ) const noexcept
   {
      std::uint64_t bits = 0;
      std::memcpy( &bits, &k.time, sizeof( bits ) );
      return std::hash< std::uint64_t >()( bits * 0x9e3779b97f4a7c15ull ^ std::uint64_t( k.run ) );
   }
};

}  // namespace benchlog::postgres::detail
