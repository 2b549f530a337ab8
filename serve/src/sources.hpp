// The connections of the data layer: SQLite through the one SQLite layer, opened
// read-only and untrusted with checks before use, and PostgreSQL through
// storage::open_backend, behind one small interface (store.cpp reads through it).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "store.hpp"

namespace benchlog::serve::detail {


struct cursor {
   virtual ~cursor() = default;
   [[nodiscard]] virtual bool null( int i ) const = 0;
   [[nodiscard]] virtual std::int64_t integer( int i ) const = 0;
   [[nodiscard]] virtual double real( int i ) const = 0;   // NaN when missing or not a number
   [[nodiscard]] virtual std::string text( int i ) const = 0;
};

using row_function = std::function< void( const cursor& ) >;

struct store::source {
   virtual ~source() = default;
   [[nodiscard]] virtual std::string placeholder( int i ) const = 0;
   // Columns (name, declared type) of a table; empty when it does not exist.
   virtual std::vector< std::pair< std::string, std::string > > columns( const std::string& table ) = 0;
   virtual void query( const std::string& sql, const std::vector< std::int64_t >& params, const row_function& row ) = 0;
   [[nodiscard]] virtual bool live() const { return false; }
};


// "1.5" -> 1.5, "true"/"false" -> 1/0 (MoveIt 2), anything else NaN (a comma decimal
// too, as in the report: text until benchlog migrate repairs it); benchlog::read_stored_text.
double parse_value( const std::string& s );
std::int64_t now_ms();

// The connection for an SQLite path or a PostgreSQL target (storage::is_postgres_target).
std::unique_ptr< store::source > open_source( const std::string& target, const limits& l, bool untrusted );

}  // namespace benchlog::serve::detail
