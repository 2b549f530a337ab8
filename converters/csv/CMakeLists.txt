# benchlog::csv: the runs, progress, experiments and planners tables of logs as CSV (spec/csv.md).
add_library(benchlog_csv
  src/csv.cpp
  src/scan_planners.cpp
)
add_library(benchlog::csv ALIAS benchlog_csv)
set_target_properties(benchlog_csv PROPERTIES OUTPUT_NAME benchlog_csv EXPORT_NAME csv)
target_include_directories(benchlog_csv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_csv PUBLIC cxx_std_17)
target_link_libraries(benchlog_csv PUBLIC benchlog::format benchlog::json PRIVATE $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_csv EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/csv.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
