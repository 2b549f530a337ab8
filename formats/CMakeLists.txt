# The log's other formats: its JSON document and JSON Lines (json), CSV tables (csv), and
# `benchlog convert` between them for every front end (convert). Each subdirectory is one library.
foreach(part IN ITEMS json csv convert)
  add_subdirectory(${part})
endforeach()
