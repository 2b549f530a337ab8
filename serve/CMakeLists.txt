# benchlog::serve: `benchlog serve`, the interactive viewer (docs/serve-api.md).
# Built when Debian's cpp-httplib, librsvg and cairo are found (libcpp-httplib-dev,
# librsvg2-dev, libcairo2-dev); otherwise the command is left out.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(BENCHLOG_HTTPLIB QUIET IMPORTED_TARGET GLOBAL cpp-httplib)
  pkg_check_modules(BENCHLOG_RSVG QUIET IMPORTED_TARGET GLOBAL librsvg-2.0 cairo cairo-pdf)
endif()
if(NOT BENCHLOG_HTTPLIB_FOUND OR NOT BENCHLOG_RSVG_FOUND OR NOT TARGET benchlog_report OR NOT TARGET benchlog_compare OR NOT TARGET benchlog::backends)
  message(STATUS "benchlog serve: not built (needs libcpp-httplib-dev, librsvg2-dev, libcairo2-dev)")
  return()
endif()

# The page's files, embedded at build time.
file(GLOB benchlog_web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
list(FILTER benchlog_web_files EXCLUDE REGEX "(~|\\.swp)$")
list(SORT benchlog_web_files)
set(benchlog_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
add_custom_command(OUTPUT ${benchlog_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${benchlog_assets_cpp}" "-DFILES=${benchlog_web_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${benchlog_web_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding serve/web" VERBATIM)

add_library(benchlog_serve
  src/charts.cpp
  src/convert.cpp
  src/render.cpp
  src/server.cpp
  src/sources.cpp
  src/store.cpp
  src/views.cpp
  ${benchlog_assets_cpp}
)
add_library(benchlog::serve ALIAS benchlog_serve)
set_target_properties(benchlog_serve PROPERTIES OUTPUT_NAME benchlog_serve EXPORT_NAME serve)
target_include_directories(benchlog_serve PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src ${PROJECT_SOURCE_DIR}/analysis/report/src)
target_compile_features(benchlog_serve PUBLIC cxx_std_17)
target_link_libraries(benchlog_serve
  PUBLIC benchlog::format   # benchlog/error.hpp
  PRIVATE benchlog_report benchlog_compare benchlog::backends benchlog::storage benchlog::sqlite SQLite::SQLite3 nlohmann_json::nlohmann_json
          PkgConfig::BENCHLOG_HTTPLIB PkgConfig::BENCHLOG_RSVG Threads::Threads $<BUILD_INTERFACE:benchlog_warnings>)
# Whatever links this library (the CLI) has the command: BENCHLOG_HAVE_SERVE.
target_compile_definitions(benchlog_serve PUBLIC BENCHLOG_HAVE_SERVE)
