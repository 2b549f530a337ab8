# benchlog::report: the HTML report (inline SVG) of an OMPL benchmark database.
# The database reader is a library of its own (benchlog::report_data), which
# benchlog::compare reads databases with too.
add_library(benchlog_report_data
  src/database.cpp
  src/identity.cpp
  src/statistics.cpp
  src/text.cpp
)
add_library(benchlog::report_data ALIAS benchlog_report_data)
set_target_properties(benchlog_report_data PROPERTIES OUTPUT_NAME benchlog_report_data EXPORT_NAME report_data POSITION_INDEPENDENT_CODE ON)
target_include_directories(benchlog_report_data PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(benchlog_report_data PUBLIC cxx_std_17)
target_link_libraries(benchlog_report_data PRIVATE benchlog::sqlite SQLite::SQLite3 $<BUILD_INTERFACE:benchlog_warnings>)

add_library(benchlog_report
  src/comparison_sections.cpp
  src/labels.cpp
  src/plots.cpp
  src/progress_sections.cpp
  src/report.cpp
  src/run_sections.cpp
  src/setup_section.cpp
  src/svg.cpp
)
add_library(benchlog::report ALIAS benchlog_report)
set_target_properties(benchlog_report PROPERTIES OUTPUT_NAME benchlog_report EXPORT_NAME report)
target_include_directories(benchlog_report PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_report PUBLIC cxx_std_17)
target_link_libraries(benchlog_report PUBLIC benchlog_report_data PRIVATE SQLite::SQLite3 $<BUILD_INTERFACE:benchlog_warnings>)
# The comparison section (benchlog::compare, built after this directory).
if(EXISTS ${PROJECT_SOURCE_DIR}/converters/compare/CMakeLists.txt)
  target_link_libraries(benchlog_report PRIVATE benchlog_compare)
endif()

install(TARGETS benchlog_report_data benchlog_report EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/report.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
