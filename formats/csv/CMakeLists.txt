# benchlog::csv: the runs, progress, experiments and planners tables of logs as CSV (spec/csv.md).
benchlog_add_library(csv
  SOURCES src/csv.cpp src/scan_planners.cpp
  HEADERS csv.hpp
  PUBLIC benchlog::format
  PRIVATE $<BUILD_INTERFACE:benchlog::format_detail>)
