# Black-box hostile-input suite for `benchlog serve` (issue 24): raw sockets and HTTP from
# Debian's python3 against one server (uploads that are not SQLite, corrupt and booby-trapped
# databases, hostile names, `..` paths, huge headers and bodies, slow clients). Runs under the
# sanitizers too: that is where a memory error on hostile input shows.
add_test(NAME serve_hostile COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile.py --benchlog $<TARGET_FILE:benchlog>
  --source ${PROJECT_SOURCE_DIR} --shared ${BENCHLOG_SHARED_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(serve_hostile PROPERTIES LABELS serve TIMEOUT 240 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
