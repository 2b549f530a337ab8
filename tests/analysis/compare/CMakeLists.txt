# benchlog compare: the statistics against scipy and R, calibration and power by
# simulation, real logs of benchlog-produce, the command line and its speed.
benchlog_add_test(compare_test
  SOURCES statistics_test.cpp calibration_test.cpp command_test.cpp corpus_test.cpp
  LIBRARIES benchlog::compare SQLite::SQLite3 nlohmann_json::nlohmann_json
  LABELS compare
  TIMEOUT 600)
target_compile_definitions(compare_test PRIVATE BENCHLOG_COMPARE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(TARGET benchlog-produce)
  add_dependencies(compare_test benchlog-produce)
  target_compile_definitions(compare_test PRIVATE BENCHLOG_PRODUCE_EXE="$<TARGET_FILE:benchlog-produce>")
endif()
