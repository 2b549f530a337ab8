# The browser suite (issue 24): Debian's chromium driven by puppeteer-core (pinned in
# package-lock.json, installed by the browser_npm_ci fixture into the build tree; it never
# downloads a browser) against `benchlog serve` on a generated campaign, the corpus, the
# fixtures/db databases and a PostgreSQL cluster of its own. Needs node >= 18, npm, chromium,
# sqlite3, pdfinfo/pdffonts (poppler-utils). Label no_sanitize: a second run under the
# sanitizers would double its time for little (tests/serve/hostile runs the server under
# them), and chromium itself is not instrumented.
set(browser_node ${CMAKE_CURRENT_BINARY_DIR}/node)
foreach(file package.json package-lock.json suite.mjs)
  configure_file(${file} ${browser_node}/${file} COPYONLY)
endforeach()

add_test(NAME browser_npm_ci COMMAND npm ci --no-audit --no-fund --loglevel=error WORKING_DIRECTORY ${browser_node})
set_tests_properties(browser_npm_ci PROPERTIES FIXTURES_SETUP browser_npm LABELS "browser;no_sanitize" TIMEOUT 300)

add_test(NAME browser_suite COMMAND node ${browser_node}/suite.mjs --benchlog $<TARGET_FILE:benchlog>
  --source ${PROJECT_SOURCE_DIR} --shared ${BENCHLOG_SHARED_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(browser_suite PROPERTIES FIXTURES_REQUIRED browser_npm LABELS "browser;no_sanitize" TIMEOUT 300 SKIP_RETURN_CODE 77)
