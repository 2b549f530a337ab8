# The command line: `benchlog validate` and `conform`, every command against every
# class of bad input, benchlog-produce (produce/), and the installed package used by the
# standalone example examples/emit_log.
benchlog_add_test(conform_test SOURCES conform_test.cpp LIBRARIES benchlog_cli nlohmann_json::nlohmann_json)
# benchlog::error's kinds and their one mapping to exit codes (cli::run); iequals.
benchlog_add_test(error_kinds_test SOURCES error_kinds_test.cpp LIBRARIES benchlog_cli)
# `benchlog validate` run as a process on the fixtures and the corpus (label format, as before).
benchlog_add_test(validate_test SOURCES validate_test.cpp
  LIBRARIES benchlog::format nlohmann_json::nlohmann_json LABELS format TIMEOUT 120)
target_include_directories(validate_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/format)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/produce/CMakeLists.txt)
  add_subdirectory(produce)
endif()

# Installs this build tree into a fresh prefix, builds examples/emit_log against
# it with find_package(benchlog), runs it, and checks its log with the installed
# benchlog, `benchlog merge` and ompl_benchmark_statistics.
set(emit_log_linker_flags "")
if(BENCHLOG_SANITIZE)
  set(emit_log_linker_flags "-fsanitize=address,undefined")
endif()
add_test(NAME emit_log_install
  COMMAND ${CMAKE_COMMAND}
    -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/emit_log_install
    -DSHARED_DIR=${BENCHLOG_SHARED_DIR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DLINKER_FLAGS=${emit_log_linker_flags}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(emit_log_install PROPERTIES TIMEOUT 1200 LABELS "install" RUN_SERIAL TRUE)

# Every command against every class of bad input (missing, directory, unreadable,
# not a log, not a benchmark database, binary, bad and mistyped options), run as
# processes; directories as inputs; temporary files after SIGINT.
benchlog_add_test(errors_test SOURCES errors_test.cpp LABELS cli TIMEOUT 300)
if(TARGET benchlog-produce)
  target_compile_definitions(errors_test PRIVATE BENCHLOG_PRODUCE_EXE="$<TARGET_FILE:benchlog-produce>")
  add_dependencies(errors_test benchlog-produce)
else()
  target_compile_definitions(errors_test PRIVATE BENCHLOG_PRODUCE_EXE="")
endif()

# Experiment identity in CSV and JSON Lines: the public corpus merged, exported,
# every row joined to exactly one experiment (spec/csv.md). Needs ../shared.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME csv_identity
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/csv_identity.py $<TARGET_FILE:benchlog>
      ${BENCHLOG_SHARED_DIR}/corpus/public ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(csv_identity PROPERTIES LABELS "cli;convert" TIMEOUT 120)
endif()
