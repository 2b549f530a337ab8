# Tests against a real PostgreSQL server. One throwaway cluster serves the suite:
# started by the fixture test postgres_cluster_start, stopped (also after a
# failure) by postgres_cluster_stop; run alone, the test program starts its own.
# Without server binaries the tests skip.
if(NOT TARGET benchlog::postgres)
  return()
endif()

set(state ${CMAKE_CURRENT_BINARY_DIR}/cluster.state)
add_test(NAME postgres_cluster_start COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh start ${state})
set_tests_properties(postgres_cluster_start PROPERTIES FIXTURES_SETUP postgres_cluster SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME postgres_cluster_stop COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh stop ${state})
set_tests_properties(postgres_cluster_stop PROPERTIES FIXTURES_CLEANUP postgres_cluster TIMEOUT 60)

# As benchlog_add_test (tests/CMakeLists.txt), plus the fixture and its state file.
add_executable(postgres_test postgres_test.cpp)
target_link_libraries(postgres_test PRIVATE benchlog::postgres PostgreSQL::PostgreSQL SQLite::SQLite3 GTest::gtest GTest::gtest_main benchlog_tmp_guard Threads::Threads benchlog_warnings)
# spool.hpp: an internal header of the back end, tested on its own.
target_include_directories(postgres_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/database/postgres/src)
target_compile_definitions(postgres_test PRIVATE
  BENCHLOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BENCHLOG_BINARY_DIR="${PROJECT_BINARY_DIR}"
  BENCHLOG_SHARED_DIR="${BENCHLOG_SHARED_DIR}"
  BENCHLOG_EXE="$<TARGET_FILE:benchlog>")
add_dependencies(postgres_test benchlog)
if(BENCHLOG_SANITIZE)
  target_compile_options(postgres_test PRIVATE -O0)
endif()
gtest_discover_tests(postgres_test DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 180 LABELS postgres FIXTURES_REQUIRED postgres_cluster ENVIRONMENT "BENCHLOG_TEST_PG_STATE=${state}")

# Servers that never answer, stall or send garbage (sockets of the test itself):
# no cluster needed, each command ends within seconds (spec/database.md, "Timeouts").
add_executable(postgres_unresponsive_test unresponsive_test.cpp)
target_link_libraries(postgres_unresponsive_test PRIVATE GTest::gtest GTest::gtest_main benchlog_tmp_guard Threads::Threads benchlog_warnings PostgreSQL::PostgreSQL SQLite::SQLite3)
target_include_directories(postgres_unresponsive_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(postgres_unresponsive_test PRIVATE
  BENCHLOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BENCHLOG_BINARY_DIR="${PROJECT_BINARY_DIR}"
  BENCHLOG_SHARED_DIR="${BENCHLOG_SHARED_DIR}"
  BENCHLOG_EXE="$<TARGET_FILE:benchlog>")
add_dependencies(postgres_unresponsive_test benchlog)
gtest_discover_tests(postgres_unresponsive_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS postgres)
