# libFuzzer targets (clang only): cmake -DBENCHLOG_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ ...
# See fuzz/README.md for the seed corpus and long runs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BENCHLOG_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

# The libraries under test get coverage instrumentation and the sanitizers too (or
# libFuzzer sees only the entry point); everything linking them gets the runtimes.
foreach(lib IN ITEMS benchlog_format benchlog_json benchlog_storage benchlog_sqlite)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

function(benchlog_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE benchlog::format)
endfunction()

benchlog_add_fuzzer(fuzz_parse parse_fuzzer.cpp)
foreach(lib IN ITEMS benchlog::json benchlog::sqlite)
  if(TARGET ${lib})
    string(REPLACE "benchlog::" "" part ${lib})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}_fuzzer.cpp)
      benchlog_add_fuzzer(fuzz_${part} ${part}_fuzzer.cpp)
      target_link_libraries(fuzz_${part} PRIVATE ${lib})
    endif()
  endif()
endforeach()

# A short run of each fuzzer on the seed corpus as a ctest test (label fuzz):
# BENCHLOG_FUZZ_SECONDS each, new inputs go to a scratch copy of the corpus.
set(BENCHLOG_FUZZ_SECONDS 60 CACHE STRING "Seconds per fuzzer in the ctest fuzz tests")
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  foreach(fuzzer IN ITEMS fuzz_parse fuzz_json fuzz_sqlite)
    if(TARGET ${fuzzer})
      set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
      if(fuzzer STREQUAL "fuzz_json")
        set(seeds ${corpus}/json)
      else()
        set(seeds ${corpus}/log)
      endif()
      add_test(NAME ${fuzzer}_short_run
        COMMAND sh -c "'${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh' '${corpus}' '$<TARGET_FILE:benchlog>' >/dev/null && mkdir -p '${corpus}/${fuzzer}-new' && exec '$<TARGET_FILE:${fuzzer}>' -max_total_time=${BENCHLOG_FUZZ_SECONDS} -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 '${corpus}/${fuzzer}-new' '${seeds}'")
      set_tests_properties(${fuzzer}_short_run PROPERTIES LABELS "fuzz;no_sanitize" TIMEOUT 600)
    endif()
  endforeach()
endif()
