target_sources(slidingarm_core PRIVATE ClopperPearson.cpp Random.cpp)
