# tests of core/study
slidingarm_add_test(test_envelope SOURCES test_envelope.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_study_records SOURCES test_study_records.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_study_summary SOURCES test_study_summary.cpp LIBS slidingarm::core LABELS core)
