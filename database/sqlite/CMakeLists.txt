# benchlog::sqlite: the one SQLite layer (sqlite_connection.hpp), the SQLite back end of
# benchlog::storage, the database layout (create_schema, current_layout_version), the
# reference's views and MySQL dump, and the database read back as logs (sqlite_reader.hpp).
benchlog_add_library(sqlite
  SOURCES
    src/backend.cpp
    src/connection.cpp
    src/mysql_dump.cpp
    src/reader.cpp
    src/schema.cpp
  HEADERS sqlite.hpp sqlite_connection.hpp sqlite_reader.hpp
  PUBLIC benchlog::storage SQLite::SQLite3)
