# benchlog::report: the HTML report (inline SVG) of an OMPL benchmark database.
# The database reader is a library of its own (benchlog::report_data), which
# benchlog::compare and benchlog serve read databases with too.
benchlog_add_library(report_data
  SOURCES src/database.cpp src/identity.cpp src/statistics.cpp src/text.cpp
  PRIVATE benchlog::sqlite SQLite::SQLite3)
# Known exception (ARCHITECTURE.md): its src/ is visible in the build (not installed) to
# compare and serve, which use report::detail::database.
target_include_directories(benchlog_report_data PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)

benchlog_add_library(report
  SOURCES
    src/comparison_sections.cpp
    src/downloads.cpp
    src/labels.cpp
    src/plots.cpp
    src/progress_sections.cpp
    src/report.cpp
    src/run_sections.cpp
    src/setup_section.cpp
    src/svg.cpp
  HEADERS report.hpp
  PUBLIC benchlog_report_data
  # The comparison section.
  PRIVATE benchlog_compare SQLite::SQLite3)
