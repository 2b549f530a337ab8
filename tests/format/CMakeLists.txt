# The format test suite (spec/format.md, spec/errors.md): grammar rules, fixtures
# with their expected diagnostics, round trips, the reference reader, and the spec
# documents against the code (`benchlog validate` itself: tests/tools/validate_test.cpp). Fast: well under a minute.
set(format_test_sources
  grammar_test.cpp
  grammar_tokens_test.cpp
  grammar_preamble_test.cpp
  grammar_planner_test.cpp
  fixtures_test.cpp
  roundtrip_test.cpp
  fast_path_test.cpp
  plain_rows_test.cpp
  reference_test.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/spec_test.cpp)
  list(APPEND format_test_sources spec_test.cpp)
endif()
benchlog_add_test(format_test
  SOURCES ${format_test_sources}
  LIBRARIES benchlog::format benchlog::format_detail taocpp::pegtl nlohmann_json::nlohmann_json SQLite::SQLite3
  LABELS format
  TIMEOUT 120)
# grammar.hpp is an implementation header of libformat.
target_include_directories(format_test PRIVATE ${PROJECT_SOURCE_DIR}/libformat/src)

# The writer API for outside libraries (benchlog/log_writer.hpp).
benchlog_add_test(log_writer_test SOURCES log_writer_test.cpp LIBRARIES benchlog::format SQLite::SQLite3)
