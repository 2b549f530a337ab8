benchlog_add_test(robustness_tests SOURCES damaged_logs_test.cpp LIBRARIES benchlog::format LABELS robustness TIMEOUT 900)
# Faults around benchlog merge/migrate, run as processes (BENCHLOG_EXE).
benchlog_add_test(robustness_merge_faults_test SOURCES merge_faults_test.cpp LIBRARIES benchlog::format SQLite::SQLite3 LABELS robustness TIMEOUT 900)
# I/O faults under benchlog's own connections: a shim VFS (fault_vfs.cpp) registered as SQLite's default.
benchlog_add_test(robustness_vfs_faults_test SOURCES vfs_faults_test.cpp fault_vfs.cpp LIBRARIES benchlog::sqlite benchlog::storage benchlog::migrate SQLite::SQLite3 LABELS robustness TIMEOUT 900)
# Thousands of damaged logs through the storage writer in process, into one database.
benchlog_add_test(robustness_damaged_merge_test SOURCES damaged_merge_test.cpp LIBRARIES benchlog::format benchlog::sqlite benchlog::storage SQLite::SQLite3 LABELS robustness TIMEOUT 900)
# fuzz/regressions/* (what the fuzzers once crashed on) through the ordinary build.
benchlog_add_test(robustness_fuzz_regressions_test SOURCES fuzz_regressions_test.cpp LIBRARIES benchlog::format benchlog::json benchlog::sqlite benchlog::storage SQLite::SQLite3 LABELS robustness)
# The same faults under the CLI's own processes: the fault VFS as an LD_PRELOAD library.
add_library(benchlog_fault_preload MODULE fault_preload.cpp fault_vfs.cpp)
target_link_libraries(benchlog_fault_preload PRIVATE SQLite::SQLite3 benchlog_warnings)
benchlog_add_test(robustness_cli_faults_test SOURCES cli_faults_test.cpp fault_vfs.cpp LIBRARIES SQLite::SQLite3 LABELS robustness TIMEOUT 900)
target_compile_definitions(robustness_cli_faults_test PRIVATE BENCHLOG_FAULT_PRELOAD="$<TARGET_FILE:benchlog_fault_preload>")
add_dependencies(robustness_cli_faults_test benchlog_fault_preload)
