# A planner library that is not OMPL writes a benchmark log with benchlog's
# writer API. Builds against an installed benchlog only:
#   cmake -S examples/emit_log -B build-emit -DCMAKE_PREFIX_PATH=<benchlog prefix>
#   cmake --build build-emit && build-emit/emit_log toy.log
cmake_minimum_required(VERSION 3.16)
project(emit_log VERSION 1.0.0 DESCRIPTION "Toy grid planners benchmarked into an OMPL-format log" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(benchlog CONFIG REQUIRED)

add_executable(emit_log main.cpp toy_planners.cpp)
target_link_libraries(emit_log PRIVATE benchlog::format)
target_compile_definitions(emit_log PRIVATE TOYPLAN_VERSION="${PROJECT_VERSION}")
