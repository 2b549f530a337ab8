// The writer's SQL (storage.hpp), read just enough to map its identifiers to the
// physical columns (SQLite compares names without case, PostgreSQL quoted names
// with it) and to recognise the inserts that go by COPY.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/storage.hpp"

namespace benchlog::postgres::detail {

struct token {
   enum class kind { word, quoted, param, other } k = kind::other;
   std::string text;   // quoted: the name without quotes; others: as written
   int number = 0;     // param: its index
};

std::vector< token > tokenize( std::string_view sql );
bool word_is( const token& t, std::string_view w ) noexcept;
// The table of a quoted name in the writer's SQL.
std::optional< storage::table > table_of( std::string_view name ) noexcept;

// What backend::state::analyze() made of a statement.
struct analysis {
   std::string sql;   // with the physical names
   bool select = false;
   std::optional< storage::table > table;
   // INSERT INTO t (c1, ...) VALUES ($1, ...) [ON CONFLICT DO NOTHING]
   bool simple_insert = false;   // with `rows` rows of parameters
   std::size_t rows = 0;
   bool on_conflict_nothing = false;
   std::vector< std::string > columns;           // physical
   std::vector< std::string > logical_columns;   // as the writer named them
};

}  // namespace benchlog::postgres::detail
