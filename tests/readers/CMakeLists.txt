# The reader suite (issue 14): every CSV table and the JSON Lines of the fixtures,
# the corpus and exported databases, loaded by pandas, polars, DuckDB, R read.csv
# and readr with default options and checked against the database; the databases
# loaded as Planner Arena's R version loads them; one storage class per column.
# Needs node + npm (the npm packages are pinned in package-lock.json and installed
# by the readers_npm_ci fixture into the build tree), Rscript with readr, DBI,
# RSQLite, dplyr, ggplot2, and Debian's python3 with pandas.
set(readers_node ${CMAKE_CURRENT_BINARY_DIR}/node)
set(readers_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(readers_db ${CMAKE_CURRENT_BINARY_DIR}/databases)
foreach(file package.json package-lock.json read_node.mjs)
  configure_file(${file} ${readers_node}/${file} COPYONLY)
endforeach()

add_test(NAME readers_npm_ci COMMAND npm ci --no-audit --no-fund --loglevel=error WORKING_DIRECTORY ${readers_node})
set_tests_properties(readers_npm_ci PROPERTIES FIXTURES_SETUP readers_npm LABELS readers TIMEOUT 300)

add_test(NAME readers_databases COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/databases.py
  --benchlog $<TARGET_FILE:benchlog> --source ${PROJECT_SOURCE_DIR} --shared ${BENCHLOG_SHARED_DIR} --out ${readers_db})
set_tests_properties(readers_databases PROPERTIES FIXTURES_SETUP readers_db LABELS readers TIMEOUT 300)

add_test(NAME readers_exports COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/suite.py
  --benchlog $<TARGET_FILE:benchlog> --source ${PROJECT_SOURCE_DIR} --shared ${BENCHLOG_SHARED_DIR}
  --work ${readers_work} --node ${readers_node} --databases ${readers_db})
set_tests_properties(readers_exports PROPERTIES FIXTURES_REQUIRED "readers_npm;readers_db" LABELS readers TIMEOUT 900
  ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

add_test(NAME readers_planner_arena COMMAND Rscript ${CMAKE_CURRENT_SOURCE_DIR}/planner_arena_load.R
  ${readers_db}/list.txt ${CMAKE_CURRENT_BINARY_DIR}/plots)
set_tests_properties(readers_planner_arena PROPERTIES FIXTURES_REQUIRED readers_db LABELS readers TIMEOUT 900)

add_test(NAME readers_storage_classes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/storage_classes.py ${readers_db}/list.txt)
set_tests_properties(readers_storage_classes PROPERTIES FIXTURES_REQUIRED readers_db LABELS readers TIMEOUT 120)

# The longest tests of the suite (readers_planner_arena about 110 s, readers_exports about
# 80 s): without costs ctest runs them last, in declaration order, and one core idles while
# they finish. High costs start them (and the fixtures they need) first, beside the rest.
set_tests_properties(readers_npm_ci readers_databases PROPERTIES COST 10000)
set_tests_properties(readers_planner_arena PROPERTIES COST 9000)
set_tests_properties(readers_exports PROPERTIES COST 8000)
