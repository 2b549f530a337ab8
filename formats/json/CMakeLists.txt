# benchlog::json: the JSON document of a log (both ways) and JSON Lines (spec/json.md).
benchlog_add_library(json
  SOURCES
    src/document_fields.cpp
    src/document_reader.cpp
    src/document_writer.cpp
    src/json_tree.cpp
    src/lines_writer.cpp
    src/planner_reader.cpp
    src/replay.cpp
  HEADERS json.hpp
  PUBLIC benchlog::format
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:benchlog::format_detail>)
