// Which back end a database argument names, and opening it: the only code of
// benchlog that knows whether PostgreSQL was built (spec/database.md, "PostgreSQL").
// A target names PostgreSQL when it is a libpq URI (postgresql://..., postgres://...)
// or "pg:" followed by libpq key=value settings ("pg:" alone: the PG* variables).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "benchlog/sqlite_connection.hpp"
#include "benchlog/storage.hpp"

namespace benchlog::storage {

bool is_postgres_target( std::string_view target ) noexcept;

// True when this build has the PostgreSQL back end.
bool postgres_available() noexcept;

// The target for messages: a password in it replaced by "***".
std::string shown_target( const std::string& target );

// A PostgreSQL target in a build without PostgreSQL (kind usage: the CLI exits 2).
class postgres_unavailable : public database_error {
public:
   explicit postgres_unavailable( const std::string& target );
};

// The back end of a target, owning its connection: PostgreSQL for a PostgreSQL
// target, else the SQLite file (created when missing) opened with `sqlite_options`.
// Throws postgres_unavailable, or database_error when it cannot be opened.
std::unique_ptr< backend > open_backend( const std::string& target, const sqlite::open_options& sqlite_options = {} );

}  // namespace benchlog::storage
