target_sources(slidingarm_core PRIVATE Envelope.cpp Study.cpp StudyRecords.cpp StudySettings.cpp StudySummary.cpp StudyVerdict.cpp)
