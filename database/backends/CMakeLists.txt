# benchlog::backends: which back end a target names and opening it (open_backend,
# is_postgres_target), merge_into (benchlog merge for every front end), and what export, info,
# migrate and compare do with PostgreSQL in every build (postgres_tasks). The only library
# compiled knowing whether PostgreSQL was built.
benchlog_add_library(backends
  SOURCES src/backends.cpp src/merge_into.cpp src/postgres_tasks.cpp
  HEADERS backends.hpp merge_into.hpp postgres_tasks.hpp
  PUBLIC benchlog::storage benchlog::sqlite benchlog::migrate)
if(TARGET benchlog::postgres)
  target_link_libraries(benchlog_backends PRIVATE benchlog::postgres)
  # Private: the consumers call the same functions in every build.
  target_compile_definitions(benchlog_backends PRIVATE BENCHLOG_HAVE_POSTGRESQL)
endif()
