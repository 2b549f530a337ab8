# benchlog report: numbers against SQL, well-formed HTML, hostile databases, the
# CLI, scale, and a headless Chromium screenshot (skipped without chromium).
benchlog_add_test(report_test
  SOURCES report_numbers_test.cpp report_robustness_test.cpp report_units_test.cpp
  LIBRARIES benchlog::report SQLite::SQLite3)
# The building blocks are tested directly.
target_include_directories(report_test PRIVATE ${PROJECT_SOURCE_DIR}/analysis/report/src)

benchlog_add_test(report_screenshot_test
  SOURCES report_screenshot_test.cpp
  LIBRARIES benchlog::report SQLite::SQLite3
  LABELS browser)
