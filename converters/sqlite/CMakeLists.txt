# benchlog::sqlite: the SQLite back end of benchlog::storage, the database layout
# (create_schema, current_layout_version), the reference's views and MySQL dump.
add_library(benchlog_sqlite
  src/backend.cpp
  src/connection.cpp
  src/mysql_dump.cpp
  src/schema.cpp
)
add_library(benchlog::sqlite ALIAS benchlog_sqlite)
set_target_properties(benchlog_sqlite PROPERTIES OUTPUT_NAME benchlog_sqlite EXPORT_NAME sqlite)
target_include_directories(benchlog_sqlite PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_sqlite PUBLIC cxx_std_17)
target_link_libraries(benchlog_sqlite PUBLIC benchlog::storage SQLite::SQLite3
  PRIVATE $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_sqlite EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/sqlite.hpp include/benchlog/sqlite_connection.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
