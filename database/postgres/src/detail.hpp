// Thin RAII helpers over libpq for the back end's own queries.
#pragma once

#include <libpq-fe.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/postgres.hpp"

namespace benchlog::postgres::detail {

// The advisory lock that serializes schema changes (create_schema, add_column,
// update_views) between processes: pg_advisory_xact_lock(lock_class, lock_schema).
inline constexpr int lock_class = 0x62656e63;   // "benc"
inline constexpr int lock_schema = 1;

class result {
public:
   result() = default;
   explicit result( PGresult* r ) noexcept : m_r( r ) {}
   ~result() { PQclear( m_r ); }
   result( result&& o ) noexcept : m_r( o.m_r ) { o.m_r = nullptr; }
   result& operator=( result&& o ) noexcept
   {
      if( this != &o ) {
         PQclear( m_r );
         m_r = o.m_r;
         o.m_r = nullptr;
      }
      return *this;
   }
   result( const result& ) = delete;
   result& operator=( const result& ) = delete;

   PGresult* get() const noexcept { return m_r; }
   int rows() const noexcept { return m_r == nullptr ? 0 : PQntuples( m_r ); }
   int columns() const noexcept { return m_r == nullptr ? 0 : PQnfields( m_r ); }
   bool null( int row, int column ) const noexcept { return PQgetisnull( m_r, row, column ) != 0; }
   std::string_view text( int row, int column ) const noexcept
   {
      return std::string_view( PQgetvalue( m_r, row, column ), std::size_t( PQgetlength( m_r, row, column ) ) );
   }
   std::int64_t integer( int row, int column ) const;
   std::int64_t affected() const noexcept;

private:
   PGresult* m_r = nullptr;
};

// Whether a failure concerns the data of the log only (SQLSTATE classes 22 data
// exception, 23 integrity constraint, 42 syntax or undefined object, 54 program
// limit) rather than the server or the connection.
bool data_error( std::string_view sqlstate ) noexcept;

// Deadlock or serialization failure: the transaction may simply be run again.
bool retryable( std::string_view sqlstate ) noexcept;

// Throws error for a result that is not `expected` (PGRES_COMMAND_OK, ...).
void check( PGconn* c, const result& r, ExecStatusType expected, std::string_view doing );
void check( PGconn* c, const result& r, ExecStatusType expected1, ExecStatusType expected2, std::string_view doing );

// Every wait for the server is bounded (the connection is non-blocking): when it
// says nothing for answer_timeout() seconds (BENCHLOG_PG_TIMEOUT, default 300, 0 no
// limit) the call throws error (fatal), naming the host. The connection then stays
// busy, so that later statements fail at once instead of waiting again.
double answer_timeout();
// Waits until the socket can be read (or, with `write`, also written).
void wait( PGconn* c, bool write, std::string_view doing );
// Sends what libpq has buffered.
void flush( PGconn* c, std::string_view doing );
// PQgetResult with the deadline.
PGresult* next_result( PGconn* c, std::string_view doing );
// PQputCopyData and PQputCopyEnd with the deadline (put_copy: false when the connection failed).
bool put_copy( PGconn* c, const char* bytes, std::size_t size, std::string_view doing );
void end_copy( PGconn* c, const char* failure, std::string_view doing );
// ROLLBACK, ignoring any failure (for the clean-up after one).
void rollback( PGconn* c ) noexcept;

// Runs SQL without parameters (several statements: the last one's result is
// `expected` or `also`).
result exec( PGconn* c, const std::string& sql, ExecStatusType expected = PGRES_COMMAND_OK, ExecStatusType also = PGRES_EMPTY_QUERY );

// Runs SQL with text parameters (nullopt = NULL).
result exec_params( PGconn* c, const std::string& sql, const std::vector< std::optional< std::string > >& params, ExecStatusType expected = PGRES_TUPLES_OK );

// A string literal for SQL that takes none as a parameter (COMMENT ON).
std::string literal( PGconn* c, std::string_view text );

// ASCII case-insensitive equality, as SQLite compares identifiers.
bool iequals( std::string_view a, std::string_view b ) noexcept;

// The physical name of a column: the SQLite name when it fits (under 64 bytes),
// otherwise "benchlog_" and 32 hex digits of its SHA-256.
std::string pg_name_of( std::string_view name );

// The comment that records what PostgreSQL cannot: the SQLite declared type and,
// for a renamed column, the SQLite name; and its reading.
std::string column_comment( std::string_view declared_type, std::string_view name, std::string_view pg_name );
void read_comment( std::string_view comment, column& c );

// The text PostgreSQL reads a number as, when it differs from the log's: values
// that SQLite reads as infinite or as 0 (out of double's range) are accepted by
// SQLite but refused by PostgreSQL's float8in. Returns false when `text` can stay.
bool normalize_real( std::string_view text, std::string& out );

}  // namespace benchlog::postgres::detail
