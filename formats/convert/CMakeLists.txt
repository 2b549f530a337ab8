# benchlog::convert: `benchlog convert` as one library call (a log or its JSON document
# to a log, the JSON document, JSON Lines or CSV) for every front end (the command, Python).
benchlog_add_library(convert
  SOURCES src/convert.cpp
  HEADERS convert.hpp
  PUBLIC benchlog::format benchlog::csv benchlog::json)
