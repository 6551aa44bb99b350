target_sources(slidingarm_core PRIVATE Interrupt.cpp ParallelRunner.cpp Runner.cpp)
