# Durability under simulated power cuts (spec/robustness.md, "Power cuts"), label
# durability. crash_preload.cpp is the simulator, LD_PRELOADed into the processes under
# test (the CLI, Python, benchlog-produce); the suites sweep a sample of its crash points,
# seeded by the date (full_sweep.sh sweeps them all). Under AddressSanitizer the preload
# of an uninstrumented library is refused, so the suites skip there (as tests/robustness's
# cli_faults do) and the normal pass is the one that counts.
add_library(benchlog_crash_preload MODULE crash_preload.cpp)
target_link_libraries(benchlog_crash_preload PRIVATE SQLite::SQLite3 ${CMAKE_DL_LIBS} benchlog_warnings)

set(durability_defs BENCHLOG_CRASH_PRELOAD="$<TARGET_FILE:benchlog_crash_preload>")
if(TARGET benchlog_python AND Python3_EXECUTABLE)
  # The interpreter the module was built for.
  list(APPEND durability_defs BENCHLOG_PYTHON_DIR="${PROJECT_BINARY_DIR}/python" BENCHLOG_PYTHON3="${Python3_EXECUTABLE}")
endif()
if(TARGET benchlog-produce)
  list(APPEND durability_defs BENCHLOG_PRODUCE_EXE="$<TARGET_FILE:benchlog-produce>")
endif()

foreach(suite IN ITEMS sqlite files)
  benchlog_add_test(durability_${suite}_test SOURCES ${suite}_crash_test.cpp LIBRARIES SQLite::SQLite3 LABELS durability TIMEOUT 600)
  target_include_directories(durability_${suite}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/robustness)
  target_compile_definitions(durability_${suite}_test PRIVATE ${durability_defs})
  add_dependencies(durability_${suite}_test benchlog_crash_preload)
  if(TARGET benchlog_python)
    add_dependencies(durability_${suite}_test benchlog_python)
  endif()
  if(TARGET benchlog-produce)
    add_dependencies(durability_${suite}_test benchlog-produce)
  endif()
endforeach()

# The PostgreSQL server killed under concurrent writers (its own throwaway cluster,
# tests/database/postgres/cluster.sh; skipped without server binaries). No preload: it runs
# under the sanitizers too.
if(TARGET benchlog::postgres)
  benchlog_add_test(durability_postgres_test SOURCES postgres_crash_test.cpp LIBRARIES PostgreSQL::PostgreSQL SQLite::SQLite3 Threads::Threads LABELS durability TIMEOUT 600)
  target_include_directories(durability_postgres_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/database/postgres ${PROJECT_SOURCE_DIR}/tests/robustness)
  add_dependencies(durability_postgres_test benchlog_crash_preload)
  target_compile_definitions(durability_postgres_test PRIVATE ${durability_defs})
endif()
