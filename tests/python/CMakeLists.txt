# pytest suites of the Python module (python/), label `python`: each file is one
# ctest test run by the interpreter the module was built for, against the module
# in the build tree. Their tmp_path folders are in the build tree (--basetemp, emptied
# by the next run), not in $TMPDIR, where pytest would keep the last three runs'.
if(NOT BENCHLOG_PYTHON)
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, pandas, matplotlib" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
if(NOT missing EQUAL 0)
  message(WARNING "tests/python not registered: ${Python3_EXECUTABLE} lacks pytest, numpy, pandas or matplotlib "
    "(Debian: python3-pytest python3-numpy python3-pandas python3-matplotlib)")
  return()
endif()

set(python_test_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}
  BENCHLOG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  BENCHLOG_BINARY_DIR=${PROJECT_BINARY_DIR}
  BENCHLOG_SHARED_DIR=${BENCHLOG_SHARED_DIR}
  BENCHLOG_EXE=$<TARGET_FILE:benchlog>
  BENCHLOG_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  PYTHONDONTWRITEBYTECODE=1)
if(TARGET benchlog-produce)
  list(APPEND python_test_env BENCHLOG_PRODUCE=$<TARGET_FILE:benchlog-produce>)
endif()

foreach(suite IN ITEMS validate read writer merge merge_parity conventions postgres threads example deb)
  add_test(NAME python_${suite}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${suite} ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${suite} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${python_test_env}")
endforeach()
# cpack builds the whole package (every installed target): once, alone, with time to spare.
set_tests_properties(python_deb PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE LABELS "python;install")
