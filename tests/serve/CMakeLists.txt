# benchlog serve (issue 24): the data layer and the renderers against SQL queries on
# the fixtures and the corpus databases, escaping of hostile names, uploads through
# the HTTP server in-process (merge, limits, sessions). Label serve.
if(NOT TARGET benchlog_serve)
  return()
endif()
benchlog_add_test(serve_test
  SOURCES serve_data_test.cpp serve_http_test.cpp
  LIBRARIES benchlog::serve benchlog_report SQLite::SQLite3 nlohmann_json::nlohmann_json PkgConfig::BENCHLOG_HTTPLIB
  LABELS serve TIMEOUT 120)
target_include_directories(serve_test PRIVATE ${PROJECT_SOURCE_DIR}/serve/src ${PROJECT_SOURCE_DIR}/analysis/report/src)

# On a live PostgreSQL database (a cluster of its own, as the postgres suite's test
# program run alone; skips without server binaries).
if(TARGET benchlog::postgres)
  benchlog_add_test(serve_postgres_test
    SOURCES serve_postgres_test.cpp
    LIBRARIES benchlog::serve PostgreSQL::PostgreSQL SQLite::SQLite3
    LABELS "serve;postgres" TIMEOUT 180)
  target_include_directories(serve_postgres_test PRIVATE ${PROJECT_SOURCE_DIR}/serve/src ${PROJECT_SOURCE_DIR}/analysis/report/src ${PROJECT_SOURCE_DIR}/tests/database/postgres)
endif()

add_subdirectory(hostile)
