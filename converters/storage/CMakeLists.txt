# benchlog::storage: the one writer of `benchlog merge` (schema evolution,
# planner dedup, enums, ids, value mapping, fixes) over a back-end interface.
add_library(benchlog_storage
  src/backend.cpp
  src/input_files.cpp
  src/merge.cpp
  src/merge_writer.cpp
  src/reader.cpp
  src/reference_text.cpp
  src/row_writer.cpp
  src/schema_evolution.cpp
  src/sha256.cpp
  src/value_rules.cpp
)
add_library(benchlog::storage ALIAS benchlog_storage)
set_target_properties(benchlog_storage PROPERTIES OUTPUT_NAME benchlog_storage EXPORT_NAME storage)
target_include_directories(benchlog_storage PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_storage PUBLIC cxx_std_17)
target_link_libraries(benchlog_storage PUBLIC benchlog::format Threads::Threads
  PRIVATE $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_storage EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/storage.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
install(FILES include/benchlog/postgres_summary.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
