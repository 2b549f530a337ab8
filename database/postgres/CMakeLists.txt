# benchlog::postgres: the PostgreSQL back end of benchlog::storage (many merging
# processes on one server) and the export of such a database to SQLite. Built
# only with -DBENCHLOG_POSTGRESQL=ON (the default when libpq-dev is found).
if(NOT BENCHLOG_POSTGRESQL)
  return()
endif()

benchlog_add_library(postgres
  SOURCES
    src/backend.cpp
    src/connection.cpp
    src/export.cpp
    src/libpq_on_demand.cpp
    src/log_state.cpp
    src/schema.cpp
    src/statements.cpp
    src/summary.cpp
    src/values.cpp
    src/writer_sql.cpp
  HEADERS postgres.hpp
  # In the build, libpq is loaded on first use (src/libpq_on_demand.cpp): only its
  # headers are needed here. It stays out of the installed package's target list
  # (its config does not look for PostgreSQL): the library file is named directly there.
  PUBLIC benchlog::storage benchlog::sqlite $<INSTALL_INTERFACE:${PostgreSQL_LIBRARIES}> ${CMAKE_DL_LIBS}
  PRIVATE benchlog::format SQLite::SQLite3)
target_include_directories(benchlog_postgres SYSTEM PRIVATE ${PostgreSQL_INCLUDE_DIRS})
