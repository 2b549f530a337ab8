# benchlog::postgres: the PostgreSQL back end of benchlog::storage (many merging
# processes on one server) and the export of such a database to SQLite. Built
# only with -DBENCHLOG_POSTGRESQL=ON (the default when libpq-dev is found).
if(NOT BENCHLOG_POSTGRESQL)
  return()
endif()

add_library(benchlog_postgres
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
)
add_library(benchlog::postgres ALIAS benchlog_postgres)
set_target_properties(benchlog_postgres PROPERTIES OUTPUT_NAME benchlog_postgres EXPORT_NAME postgres)
target_include_directories(benchlog_postgres PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_postgres PUBLIC cxx_std_17)
# In the build, libpq is loaded on first use (src/libpq_on_demand.cpp): only its
# headers are needed here. It stays out of the installed package's target list
# (its config does not look for PostgreSQL): the library file is named directly there.
target_include_directories(benchlog_postgres SYSTEM PRIVATE ${PostgreSQL_INCLUDE_DIRS})
target_link_libraries(benchlog_postgres
  PUBLIC benchlog::storage benchlog::sqlite $<INSTALL_INTERFACE:${PostgreSQL_LIBRARIES}> ${CMAKE_DL_LIBS}
  PRIVATE benchlog::format SQLite::SQLite3 $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_postgres EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/postgres.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
