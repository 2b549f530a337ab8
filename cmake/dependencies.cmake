# Every dependency comes from a Debian package (scripts/setup.sh installs them).
find_package(pegtl 3 CONFIG REQUIRED)          # tao-pegtl-dev
find_package(SQLite3 REQUIRED)                 # libsqlite3-dev
find_package(nlohmann_json 3 CONFIG REQUIRED)  # nlohmann-json3-dev
find_package(fmt CONFIG REQUIRED)              # libfmt-dev
find_package(CLI11 CONFIG REQUIRED)            # libcli11-dev
find_package(Threads REQUIRED)

# OMPL's config sets variables only; wrap it in a local imported target. Programs
# that link it are compiled with NDEBUG: Debian's 1.5.2 headers assert otherwise.
find_package(ompl CONFIG QUIET)                # libompl-dev
if(OMPL_FOUND AND NOT TARGET benchlog_ompl)
  add_library(benchlog_ompl INTERFACE IMPORTED GLOBAL)
  target_include_directories(benchlog_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  # The config also lists Boost .so links that libompl-dev does not install; libompl.so needs them itself.
  list(FILTER OMPL_LIBRARIES EXCLUDE REGEX "/libboost_[a-z_]+[.]so$")
  target_link_libraries(benchlog_ompl INTERFACE ${OMPL_LIBRARIES})
  target_compile_definitions(benchlog_ompl INTERFACE NDEBUG)
  add_library(benchlog::ompl ALIAS benchlog_ompl)
endif()

find_package(PostgreSQL QUIET)                 # libpq-dev
include(CMakeDependentOption)
cmake_dependent_option(BENCHLOG_POSTGRESQL "Build the PostgreSQL back end" ON "PostgreSQL_FOUND" OFF)

if(BENCHLOG_BUILD_TESTS)
  find_package(GTest REQUIRED)                 # libgtest-dev
  include(GoogleTest)
endif()
if(BENCHLOG_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)         # libbenchmark-dev
  if(NOT benchmark_FOUND)
    set(BENCHLOG_BUILD_BENCHMARKS OFF)
  endif()
endif()
