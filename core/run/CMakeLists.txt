target_sources(slidingarm_core PRIVATE Interrupt.cpp Pacer.cpp ParallelRunner.cpp Runner.cpp Spec.cpp Sweep.cpp)
