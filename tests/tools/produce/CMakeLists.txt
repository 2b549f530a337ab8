# benchlog-produce: its problems and planners in process, the program through
# Debian's ompl_benchmark_statistics (the reference reader).
if(NOT TARGET benchlog-produce)
  return()
endif()
find_program(BENCHLOG_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)

benchlog_add_test(produce_test SOURCES produce_test.cpp LIBRARIES benchlog_produce_core SQLite::SQLite3 TIMEOUT 120 LABELS produce)
add_dependencies(produce_test benchlog-produce)
target_compile_definitions(produce_test PRIVATE
  BENCHLOG_PRODUCE_EXE="$<TARGET_FILE:benchlog-produce>"
  BENCHLOG_OMPL_BENCHMARK_STATISTICS="${BENCHLOG_OMPL_BENCHMARK_STATISTICS}")
