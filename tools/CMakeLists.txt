add_subdirectory(benchlog)
if(BENCHLOG_PRODUCE AND TARGET benchlog::ompl AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/produce/CMakeLists.txt)
  add_subdirectory(produce)
endif()
