# benchlog merge and the database layer: differential tests against Debian's
# ompl_benchmark_statistics, the deliberate fixes, safety (atomicity, re-merge,
# concurrency, --replace, kill), exit codes.
set(database_libraries benchlog::sqlite benchlog::storage benchlog::format SQLite::SQLite3)
benchlog_add_test(database_differential_test SOURCES differential_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 300)
benchlog_add_test(database_fixes_test SOURCES fixes_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 120)
# The value repair (true/false, NaN spellings, comma decimals): one rule, and merge's fast path agreeing with it.
benchlog_add_test(database_value_repair_test SOURCES value_repair_test.cpp LIBRARIES benchlog::storage LABELS database TIMEOUT 60)
target_include_directories(database_value_repair_test PRIVATE ${PROJECT_SOURCE_DIR}/database/storage/src)
# benchlog/reference_schema.hpp against SQLite and the database layer.
benchlog_add_test(database_reference_schema_test SOURCES reference_schema_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 60)
benchlog_add_test(database_safety_test SOURCES safety_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 300)
# Hostile databases through every command that opens one and the Python module.
benchlog_add_test(database_hostile_test SOURCES hostile_test.cpp LIBRARIES ${database_libraries} LABELS database TIMEOUT 300)
if(TARGET benchlog_python)
  add_dependencies(database_hostile_test benchlog_python)
  target_compile_definitions(database_hostile_test PRIVATE BENCHLOG_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
endif()
# The streaming reader of export and the log writer from events.
benchlog_add_test(database_export_stream_test SOURCES export_stream_test.cpp LIBRARIES ${database_libraries} benchlog::json LABELS database TIMEOUT 120)
# export's outputs against the SHA-256 sums of main's export before it streamed, and
# --to jsonl against convert (a shell script: it runs the CLI and sqlite3 only).
add_test(NAME database_export_identical
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_identical.sh $<TARGET_FILE:benchlog> ${PROJECT_SOURCE_DIR} ${BENCHLOG_SHARED_DIR})
set_tests_properties(database_export_identical PROPERTIES LABELS "database" TIMEOUT 300)

add_subdirectory(migrate)
add_subdirectory(postgres)
