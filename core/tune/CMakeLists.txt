target_sources(slidingarm_core PRIVATE Convergence.cpp PointEvaluation.cpp ScenarioSet.cpp SearchBox.cpp SetFigures.cpp TuneSpec.cpp Tuner.cpp)
