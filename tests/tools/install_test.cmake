# The test emit_log_install (tests/tools/CMakeLists.txt): the installed package is
# all an outside project needs to write logs that benchlog and the reference
# script accept. Run with cmake -P; fails with the output of the failed step.
cmake_minimum_required(VERSION 3.19)   # string(JSON)

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
set(log ${WORK_DIR}/toy.log)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# step(NAME OUTPUT_VARIABLE COMMAND...): runs COMMAND, stops the test if it fails.
function(step name out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${name} failed (${rc}): ${command}\n${stdout}\n${stderr}")
  endif()
  message(STATUS "${name}: ok")
  set(${out} "${stdout}" PARENT_SCOPE)
endfunction()

step(install ignored ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})
foreach(file include/benchlog/log_writer.hpp bin/benchlog)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install lacks ${file}")
  endif()
endforeach()

step(configure ignored ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/emit_log -B ${build}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS})
# The package found must be the installed one, not the build tree.
file(STRINGS ${build}/CMakeCache.txt found REGEX "^benchlog_DIR:")
string(FIND "${found}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "find_package(benchlog) did not use the install prefix: ${found}")
endif()
step(build ignored ${CMAKE_COMMAND} --build ${build})
step(run ignored ${build}/emit_log ${log} 5)

set(benchlog ${prefix}/bin/benchlog)
step(validate ignored ${benchlog} validate ${log})
step(conform report ${benchlog} conform --strict --format json ${log})
string(JSON warnings GET "${report}" files 0 warnings)
string(JSON verdict GET "${report}" files 0 verdict)
if(NOT warnings EQUAL 0 OR NOT verdict STREQUAL "pass")
  message(FATAL_ERROR "the example's log is not clean: ${report}")
endif()

# An OMPL log to merge with: Debian OMPL 1.5.2's from the shared corpus, else a fixture written by OMPL.
set(ompl_log "")
if(EXISTS ${SHARED_DIR}/corpus/dialects/ompl-1.5.2.log)
  set(ompl_log ${SHARED_DIR}/corpus/dialects/ompl-1.5.2.log)
else()
  file(GLOB candidates ${SOURCE_DIR}/fixtures/valid/*.log)
  foreach(candidate IN LISTS candidates)
    file(STRINGS ${candidate} first LIMIT_COUNT 1)
    if(first MATCHES "^OMPL version" AND ompl_log STREQUAL "")
      set(ompl_log ${candidate})
    endif()
  endforeach()
endif()
if(ompl_log STREQUAL "")
  message(FATAL_ERROR "no OMPL log to merge with (neither the shared corpus nor fixtures/valid)")
endif()
file(STRINGS ${ompl_log} ompl_experiment REGEX "^Experiment " LIMIT_COUNT 1)
string(REGEX REPLACE "^Experiment (.* )?([^ ]+)$" "\\2" ompl_experiment "${ompl_experiment}")

find_program(PYTHON NAMES python3 REQUIRED)
# "name runs progress" per experiment of a database, one line each.
set(count_rows "import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
for name, runs, progress in db.execute('SELECT e.name, (SELECT COUNT(*) FROM runs r WHERE r.experimentid = e.id), (SELECT COUNT(*) FROM progress p JOIN runs r ON p.runid = r.id WHERE r.experimentid = e.id) FROM experiments e ORDER BY e.id'):
    print(name, runs, progress)")

function(expect_experiments name database)
  step(${name} rows ${PYTHON} -c "${count_rows}" ${database})
  # 4 planner configurations x 5 runs; the random walks record progress.
  if(NOT rows MATCHES "two_walls 20 [1-9]")
    message(FATAL_ERROR "${name}: the example's experiment is missing or incomplete in ${database}:\n${rows}")
  endif()
  if(NOT rows MATCHES "${ompl_experiment} [1-9]")
    message(FATAL_ERROR "${name}: the OMPL experiment '${ompl_experiment}' is missing in ${database}:\n${rows}")
  endif()
  message(STATUS "${name}:\n${rows}")
endfunction()

# benchlog merge: both logs into one database.
execute_process(COMMAND ${benchlog} merge --help RESULT_VARIABLE has_merge OUTPUT_QUIET ERROR_QUIET)
if(has_merge EQUAL 0)
  step(merge ignored ${benchlog} merge -d ${WORK_DIR}/merged.db ${log} ${ompl_log})
  expect_experiments("benchlog merge" ${WORK_DIR}/merged.db)
else()
  message(STATUS "benchlog merge: skipped, the installed benchlog has no merge command")
endif()

# The reference script reads the example's log alone and together with OMPL's.
if(EXISTS /usr/bin/ompl_benchmark_statistics)
  step(reference ignored /usr/bin/ompl_benchmark_statistics ${log} ${ompl_log} -d ${WORK_DIR}/reference.db)
  expect_experiments("ompl_benchmark_statistics" ${WORK_DIR}/reference.db)
else()
  message(STATUS "ompl_benchmark_statistics: skipped, not installed")
endif()
