# benchlog::storage: the one writer of `benchlog merge` (schema evolution,
# planner dedup, enums, ids, value mapping, fixes) over a back-end interface.
benchlog_add_library(storage
  SOURCES
    src/backend.cpp
    src/input_files.cpp
    src/merge.cpp
    src/merge_writer.cpp
    src/reader.cpp
    src/reference_text.cpp
    src/row_writer.cpp
    src/schema_evolution.cpp
    src/sha256.cpp
    src/value_rules.cpp
  HEADERS storage.hpp database_contents.hpp postgres_summary.hpp
  PUBLIC benchlog::format Threads::Threads)
