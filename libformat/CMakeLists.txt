# benchlog::format: grammar, data model, streaming parser, validator, writer.
# PEGTL and fmt are implementation details: no public header includes them.
# fmt is used header-only (six files of this library), so that no program links
# libfmt.so, installed consumers need neither, and the command line can carry
# its C++ runtime inside (tools/benchlog/CMakeLists.txt). The sanitizer tree,
# which carries no runtime inside, links libfmt.so instead: header-only fmt costs
# 7 s of ASan compilation per file. Its installed package then names fmt
# (BENCHLOG_FORMAT_NEEDS_FMT, cmake/benchlogConfig.cmake.in).
if(BENCHLOG_SANITIZE)
  set(BENCHLOG_FORMAT_NEEDS_FMT ON PARENT_SCOPE)
  set(benchlog_fmt fmt::fmt)
else()
  set(BENCHLOG_FORMAT_NEEDS_FMT OFF PARENT_SCOPE)
  set(benchlog_fmt $<BUILD_INTERFACE:fmt::fmt-header-only>)
endif()
# benchlog::format_detail: the one row scanner (detail/benchlog/detail/: the byte
# masks of a row, its cells and their number class) and the output helpers of
# the writers, shared by the validator and the converters. Headers only, for this
# build tree: never installed, linked PRIVATE (as $<BUILD_INTERFACE:...>).
add_library(benchlog_format_detail INTERFACE)
add_library(benchlog::format_detail ALIAS benchlog_format_detail)
target_include_directories(benchlog_format_detail INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/detail>)

benchlog_add_library(format
  SOURCES
    src/atomic_file.cpp
    src/cell_check.cpp
    src/plain_rows.cpp
    src/plain_progress_rows.cpp
    src/columns.cpp
    src/reference_schema.cpp
    src/diagnostic.cpp
    src/error.cpp
    src/dialect.cpp
    src/input_files.cpp
    src/inputs.cpp
    src/document.cpp
    src/parser.cpp
    src/parser_input.cpp
    src/validator.cpp
    src/validator_headers.cpp
    src/validator_rows.cpp
    src/value.cpp
    src/writer.cpp
    src/log_writer.cpp
    src/log_writer_output.cpp
    src/log_writer_rules.cpp
  # Its headers are installed as a folder (cmake/install.cmake).
  PRIVATE $<BUILD_INTERFACE:taocpp::pegtl> ${benchlog_fmt} $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
    $<BUILD_INTERFACE:benchlog::format_detail>)
