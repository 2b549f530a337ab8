# benchlog::report: the HTML report (inline SVG) of an OMPL benchmark database.
add_library(benchlog_report
  src/database.cpp
  src/plots.cpp
  src/report.cpp
  src/statistics.cpp
  src/svg.cpp
  src/text.cpp
)
add_library(benchlog::report ALIAS benchlog_report)
set_target_properties(benchlog_report PROPERTIES OUTPUT_NAME benchlog_report EXPORT_NAME report)
target_include_directories(benchlog_report PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_report PUBLIC cxx_std_17)
target_link_libraries(benchlog_report PRIVATE SQLite::SQLite3 $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_report EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/report.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
