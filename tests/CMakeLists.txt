# GoogleTest suites, one directory per component. benchlog_add_test() gives every
# suite the paths it needs as compile definitions.
set(BENCHLOG_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the clone (corpus, notes)")

# Every test program gets a $TMPDIR of its own and fails if a test leaves anything there
# (support/tmp_guard.cpp).
add_library(benchlog_tmp_guard OBJECT support/tmp_guard.cpp)
target_link_libraries(benchlog_tmp_guard PRIVATE GTest::gtest benchlog_warnings)

function(benchlog_add_test name)
  cmake_parse_arguments(arg "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} GTest::gtest GTest::gtest_main benchlog_tmp_guard benchlog_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    BENCHLOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BENCHLOG_BINARY_DIR="${PROJECT_BINARY_DIR}"
    BENCHLOG_SHARED_DIR="${BENCHLOG_SHARED_DIR}"
    BENCHLOG_EXE="$<TARGET_FILE:benchlog>")
  add_dependencies(${name} benchlog)
  # Under the sanitizers the suites' own code is compiled at -O0, still with both
  # sanitizers: the code under test keeps the tree's -O1, and gtest's assertions,
  # std::regex and nlohmann-json cost about half as much to instrument unoptimised
  # (tests/tools/validate_test.cpp: 14 s instead of 25 s).
  if(BENCHLOG_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${arg_TIMEOUT} LABELS "${arg_LABELS}")
endfunction()

# Mirroring the tree: format (libformat), formats, database, analysis, tools (the command line
# and benchlog-produce), serve, python; then the suites that cross modules: robustness,
# durability, readers (pandas, polars, DuckDB, R, Node), browser (Chromium).
foreach(part IN ITEMS format formats database analysis tools robustness durability python readers browser serve)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
