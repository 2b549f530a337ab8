# benchlog::convert: `benchlog convert` as one library call (a log or its JSON document
# to a log, the JSON document, JSON Lines or CSV) for every front end (the command, Python).
add_library(benchlog_convert src/convert.cpp)
add_library(benchlog::convert ALIAS benchlog_convert)
set_target_properties(benchlog_convert PROPERTIES OUTPUT_NAME benchlog_convert EXPORT_NAME convert)
target_include_directories(benchlog_convert PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(benchlog_convert PUBLIC cxx_std_17)
target_link_libraries(benchlog_convert PUBLIC benchlog::format benchlog::csv benchlog::json PRIVATE $<BUILD_INTERFACE:benchlog_warnings>)

install(TARGETS benchlog_convert EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/convert.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
