# benchlog::migrate: layout detection, schema migration to the current layout,
# database-to-database merge, and the summary behind `benchlog info`.
# The current layout (its DDL and views) is benchlog::sqlite's; value syntax is libformat's.
benchlog_add_library(migrate
  SOURCES
    src/layout.cpp
    src/merge.cpp
    src/migrate.cpp
    src/sqlite_util.cpp
    src/steps.cpp
    src/summary.cpp
  HEADERS migrate.hpp
  PUBLIC benchlog::storage
  PRIVATE benchlog::sqlite benchlog::format SQLite::SQLite3)
