# benchlog-produce: makes real OMPL benchmark logs with Debian's OMPL 1.5.2.
# The problems and planners are a library of their own so that tests/tools/produce can use them.
add_library(benchlog_produce_core STATIC spec.cpp problems.cpp planners.cpp)
target_include_directories(benchlog_produce_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(benchlog_produce_core PUBLIC benchlog::ompl PRIVATE benchlog_warnings)

add_executable(benchlog-produce main.cpp)
target_compile_definitions(benchlog-produce PRIVATE BENCHLOG_VERSION="${PROJECT_VERSION}")
target_link_libraries(benchlog-produce PRIVATE benchlog_produce_core benchlog_cli_base CLI11::CLI11 benchlog_warnings)
install(TARGETS benchlog-produce EXPORT benchlog-targets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
