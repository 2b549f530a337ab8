# benchlog::json: the JSON document of a log (both ways) and JSON Lines (spec/json.md).
add_library(benchlog_json
  src/document_fields.cpp
  src/document_reader.cpp
  src/document_writer.cpp
  src/json_tree.cpp
  src/lines_writer.cpp
  src/planner_reader.cpp
  src/replay.cpp
)
add_library(benchlog::json ALIAS benchlog_json)
set_target_properties(benchlog_json PROPERTIES OUTPUT_NAME benchlog_json EXPORT_NAME json)
target_include_directories(benchlog_json PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_features(benchlog_json PUBLIC cxx_std_17)
target_link_libraries(benchlog_json PUBLIC benchlog::format
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_json EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/json.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
install(FILES include/benchlog/detail/output_buffer.hpp include/benchlog/detail/number_text.hpp
  include/benchlog/detail/row_scan.hpp include/benchlog/detail/row_masks.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog/detail)
