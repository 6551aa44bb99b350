target_sources(slidingarm_core PRIVATE Param.cpp)
