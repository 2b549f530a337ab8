# Benchmark databases: the writer of `benchlog merge` over an abstract back end (storage), the
# SQLite layer and back end (sqlite), PostgreSQL (postgres, optional), old layouts and database
# merges (migrate), and the one library that knows which back ends were built (backends).
# postgres comes before backends, which links it when it exists.
foreach(part IN ITEMS storage sqlite postgres migrate backends)
  add_subdirectory(${part})
endforeach()
