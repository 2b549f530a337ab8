# benchlog report: numbers against SQL, well-formed HTML, hostile databases, the
# CLI, scale, the plots' downloads, and a headless Chromium screenshot (skipped without chromium).
benchlog_add_test(report_test
  SOURCES report_numbers_test.cpp report_robustness_test.cpp report_units_test.cpp
  LIBRARIES benchlog::report SQLite::SQLite3)
# The building blocks are tested directly.
target_include_directories(report_test PRIVATE ${PROJECT_SOURCE_DIR}/analysis/report/src)

benchlog_add_test(report_screenshot_test
  SOURCES report_screenshot_test.cpp
  LIBRARIES benchlog::report SQLite::SQLite3
  LABELS browser)

# The downloads of every plot in Debian's chromium (puppeteer-core of tests/browser: the script
# runs from its node folder, after its npm ci fixture). Label no_sanitize: chromium is not
# instrumented, and report_test checks the same pages under the sanitizers.
set(report_browser_node ${PROJECT_BINARY_DIR}/tests/browser/node)
configure_file(report_downloads.mjs ${report_browser_node}/report_downloads.mjs COPYONLY)
add_test(NAME report_downloads COMMAND node ${report_browser_node}/report_downloads.mjs --benchlog $<TARGET_FILE:benchlog>
  --shared ${BENCHLOG_SHARED_DIR} --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/downloads-work)
set_tests_properties(report_downloads PROPERTIES FIXTURES_REQUIRED browser_npm LABELS "browser;no_sanitize" TIMEOUT 300 SKIP_RETURN_CODE 77)
