benchlog_add_test(robustness_tests SOURCES damaged_logs_test.cpp LIBRARIES benchlog::format LABELS robustness TIMEOUT 900)
