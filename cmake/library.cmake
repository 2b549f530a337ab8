# benchlog_add_library(<part> SOURCES <file>... [HEADERS <header>...]
#                      [PUBLIC <dependency>...] [PRIVATE <dependency>...] [EXPORT_SRC])
#
# One library of the tree, as every library has it: the target benchlog_<part> and its alias
# benchlog::<part>; include/ public (in the build and as installed), src/ private; C++17; the
# warnings; installed into the package's export set. HEADERS are paths under include/benchlog
# (a "detail/x.hpp" keeps its folder) installed with it.
function(benchlog_add_library part)
  cmake_parse_arguments(arg "" "" "SOURCES;HEADERS;PUBLIC;PRIVATE" ${ARGN})
  set(target benchlog_${part})
  add_library(${target} ${arg_SOURCES})
  add_library(benchlog::${part} ALIAS ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${target} EXPORT_NAME ${part})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  endif()
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE} $<BUILD_INTERFACE:benchlog_warnings>)
  install(TARGETS ${target} EXPORT benchlog-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  foreach(header IN LISTS arg_HEADERS)
    cmake_path(GET header PARENT_PATH folder)
    install(FILES include/benchlog/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog/${folder})
  endforeach()
endfunction()
