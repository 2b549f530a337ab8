# Google Benchmark programs, one executable per benchmark file:
#   benchlog_add_benchmark(NAME SOURCES file.cpp... LIBRARIES target...)
# A benchmark whose sources or libraries are not there (yet) is skipped.
function(benchlog_add_benchmark name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES" ${ARGN})
  foreach(source IN LISTS arg_SOURCES)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
      return()
    endif()
  endforeach()
  foreach(lib IN LISTS arg_LIBRARIES)
    if(NOT TARGET ${lib})
      return()
    endif()
  endforeach()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} benchmark::benchmark benchlog_warnings)
  target_compile_definitions(${name} PRIVATE
    BENCHLOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BENCHLOG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    BENCHLOG_EXE="$<TARGET_FILE:benchlog>")
  add_dependencies(${name} benchlog)
endfunction()

benchlog_add_benchmark(convert_benchmark SOURCES convert_benchmark.cpp LIBRARIES benchlog::json benchlog::csv benchlog::format)
benchlog_add_benchmark(merge_benchmark SOURCES merge_benchmark.cpp LIBRARIES benchlog::sqlite benchlog::storage benchlog::format)
benchlog_add_benchmark(validate_benchmark SOURCES validate_benchmark.cpp LIBRARIES benchlog::format)
