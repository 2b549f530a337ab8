# benchlog::compare: is the candidate better or worse than the baseline?
# Statistics in their own files (spec/compare.md); databases read with benchlog::report_data;
# logs merged into a database for a side with benchlog::sqlite (load.cpp).
add_library(benchlog_compare
  src/adjust.cpp
  src/compare.cpp
  src/distributions.cpp
  src/load.cpp
  src/options.cpp
  src/output.cpp
  src/power.cpp
  src/proportions.cpp
  src/ranks.cpp
  src/survival.cpp
)
add_library(benchlog::compare ALIAS benchlog_compare)
set_target_properties(benchlog_compare PROPERTIES OUTPUT_NAME benchlog_compare EXPORT_NAME compare)
target_include_directories(benchlog_compare PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(benchlog_compare PUBLIC cxx_std_17)
target_link_libraries(benchlog_compare PRIVATE benchlog_report_data benchlog::sqlite benchlog::storage benchlog::migrate benchlog::format $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_compare EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/benchlog/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
