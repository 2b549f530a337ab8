# benchlog's Python module: the compiled core benchlog._benchlog (pybind11) over the
# C++ libraries, and the package python/benchlog/ (the pandas side, stubs). The build
# tree holds an importable copy: PYTHONPATH=<build>/python.
pybind11_add_module(benchlog_python MODULE NO_EXTRAS
  src/module.cpp
  src/read.cpp
  src/tables.cpp
  src/writer.cpp
  src/merge.cpp
  src/convert.cpp
)
set(package_dir ${PROJECT_BINARY_DIR}/python/benchlog)
set_target_properties(benchlog_python PROPERTIES OUTPUT_NAME _benchlog LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(benchlog_python PRIVATE BENCHLOG_VERSION="${PROJECT_VERSION}")
target_include_directories(benchlog_python PRIVATE src)
# benchlog::backends opens SQLite or PostgreSQL targets (whichever this build has).
target_link_libraries(benchlog_python PRIVATE benchlog::format benchlog::json benchlog::csv benchlog::storage benchlog::sqlite
  benchlog::backends benchlog::migrate nlohmann_json::nlohmann_json benchlog_warnings)

set(package_files __init__.py __init__.pyi py.typed _frames.py)
set(copied "")
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/benchlog/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchlog/${file})
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(benchlog_python_package ALL DEPENDS ${copied})
add_dependencies(benchlog_python benchlog_python_package)

# The install directory follows the prefix given at install time (cmake/python.cmake).
install(CODE "
  set(benchlog_python_dir \"${BENCHLOG_PYTHON_INSTALL_DIR}\")
  if(benchlog_python_dir STREQUAL \"\")
    if(CMAKE_INSTALL_PREFIX MATCHES \"^/usr/local/?$\")
      set(benchlog_python_dir lib/${benchlog_python_version_dir}/dist-packages)
    else()
      set(benchlog_python_dir lib/python3/dist-packages)
    endif()
  endif()" COMPONENT python)
install(TARGETS benchlog_python LIBRARY DESTINATION "\${benchlog_python_dir}/benchlog" COMPONENT python)
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/benchlog/)
install(FILES ${package_files} DESTINATION "\${benchlog_python_dir}/benchlog" COMPONENT python)
