target_sources(slidingarm_core PRIVATE Interrupt.cpp Pacer.cpp ParallelRunner.cpp RunLimits.cpp Runner.cpp RunReport.cpp RunSet.cpp Spec.cpp StopToken.cpp Sweep.cpp)
