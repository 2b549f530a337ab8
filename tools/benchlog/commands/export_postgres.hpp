// export DB --to sqlite -o FILE [--experiment NAME]: a PostgreSQL database written into
// an SQLite file (commands/export_postgres.cpp). Exit code 2 for a DB that is not
// PostgreSQL, a format other than sqlite, or a build without PostgreSQL.
#pragma once

#include <iosfwd>
#include <string>

#include "benchlog/backends.hpp"   // is_postgres_target: which DB arguments come here

namespace benchlog::cli {

int export_postgres( const std::string& database, const std::string& to, const std::string& output, const std::string& experiment, std::ostream& out, std::ostream& err );

}  // namespace benchlog::cli
