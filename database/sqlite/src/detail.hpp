// The back end's own helpers over the SQLite layer (benchlog/sqlite_connection.hpp).
#pragma once

#include "benchlog/ascii.hpp"
#include "benchlog/sqlite_connection.hpp"

namespace benchlog::sqlite::detail {

using benchlog::iequals;   // benchlog/ascii.hpp

}  // namespace benchlog::sqlite::detail
