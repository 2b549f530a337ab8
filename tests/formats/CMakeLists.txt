benchlog_add_test(convert_test
  SOURCES convert_test.cpp
  LIBRARIES benchlog::json benchlog::csv benchlog::format SQLite::SQLite3 nlohmann_json::nlohmann_json
  LABELS convert
  TIMEOUT 300)  # the reference exports and re-merges several databases (85 s at load 10)
target_compile_definitions(convert_test PRIVATE BENCHLOG_CONVERT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The converters' row scan against the parser's cuts (both benchlog::format_detail, private to the build tree).
benchlog_add_test(row_scan_test
  SOURCES row_scan_test.cpp
  LIBRARIES benchlog::format benchlog::format_detail
  LABELS convert)
