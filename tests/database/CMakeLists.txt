# benchlog merge and the database layer: differential tests against Debian's
# ompl_benchmark_statistics, the deliberate fixes, safety (atomicity, re-merge,
# concurrency, --replace, kill), exit codes.
set(database_libraries benchlog::sqlite benchlog::storage benchlog::format SQLite::SQLite3)
benchlog_add_test(database_differential_test SOURCES differential_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 300)
benchlog_add_test(database_fixes_test SOURCES fixes_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 120)
benchlog_add_test(database_safety_test SOURCES safety_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 300)
# Hostile databases through every command that opens one and the Python module.
benchlog_add_test(database_hostile_test SOURCES hostile_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 300)
if(TARGET benchlog_python)
  add_dependencies(database_hostile_test benchlog_python)
  target_compile_definitions(database_hostile_test PRIVATE BENCHLOG_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
endif()
