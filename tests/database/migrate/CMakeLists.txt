# Schema migration, database merge, `benchlog migrate` and `benchlog info` (spec/database.md,
# "Layouts and migrations"). Fixture databases are built from fixtures/db/*.sql at test time.
benchlog_add_test(migrate_test
  SOURCES layouts_test.cpp corpus_test.cpp faults_test.cpp merge_test.cpp reference_test.cpp cli_test.cpp
  LIBRARIES benchlog::migrate benchlog::sqlite benchlog::storage benchlog::format SQLite::SQLite3 nlohmann_json::nlohmann_json
  LABELS migrate
  TIMEOUT 240)
