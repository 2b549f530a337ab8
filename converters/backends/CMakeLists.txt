# benchlog::backends: which back end a target names and opening it (open_backend,
# is_postgres_target). The only library compiled knowing whether PostgreSQL was built.
add_library(benchlog_backends src/backends.cpp)
add_library(benchlog::backends ALIAS benchlog_backends)
set_target_properties(benchlog_backends PROPERTIES OUTPUT_NAME benchlog_backends EXPORT_NAME backends)
target_include_directories(benchlog_backends PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(benchlog_backends PUBLIC cxx_std_17)
target_link_libraries(benchlog_backends PUBLIC benchlog::storage benchlog::sqlite PRIVATE $<BUILD_INTERFACE:benchlog_warnings>)
if(TARGET benchlog::postgres)
  target_link_libraries(benchlog_backends PRIVATE benchlog::postgres)
endif()

install(TARGETS benchlog_backends EXPORT benchlog-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/benchlog/backends.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benchlog)
