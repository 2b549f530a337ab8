# libFuzzer targets (clang only): cmake -DBENCHLOG_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ ...
# See fuzz/README.md for the seed corpus and long runs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BENCHLOG_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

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
