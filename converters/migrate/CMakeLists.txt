# benchlog::migrate: layout detection, schema migration to the current layout,
# database-to-database merge, and the summary behind `benchlog info`.
add_library(benchlog_migrate
  src/layout.cpp
  src/merge.cpp
  src/migrate.cpp
  src/sqlite_util.cpp
  src/steps.cpp
  src/summary.cpp
)
add_library(benchlog::migrate ALIAS benchlog_migrate)
set_target_properties(benchlog_migrate PROPERTIES OUTPUT_NAME benchlog_migrate EXPORT_NAME migrate)
target_include_directories(benchlog_migrate PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_migrate PUBLIC cxx_std_17)
# The current layout (its DDL and views) is benchlog::sqlite's; value syntax is libformat's.
target_link_libraries(benchlog_migrate
  PRIVATE benchlog::sqlite benchlog::storage benchlog::format SQLite::SQLite3 $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_migrate EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/migrate.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
