# benchlog::compare: is the candidate better or worse than the baseline?
# Statistics in their own files (spec/compare.md); databases read with benchlog::report_data;
# logs merged into a database for a side with benchlog::sqlite, a PostgreSQL side exported
# with benchlog::backends (load.cpp).
benchlog_add_library(compare
  SOURCES
    src/adjust.cpp
    src/compare.cpp
    src/distributions.cpp
    src/load.cpp
    src/options.cpp
    src/output.cpp
    src/power.cpp
    src/proportions.cpp
    src/ranks.cpp
    src/survival.cpp
  HEADERS compare.hpp compare/adjust.hpp compare/distributions.hpp compare/power.hpp
    compare/proportions.hpp compare/ranks.hpp compare/survival.hpp
  PRIVATE benchlog_report_data benchlog::backends benchlog::sqlite benchlog::storage benchlog::migrate benchlog::format
    $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
