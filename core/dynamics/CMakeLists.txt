target_sources(slidingarm_core PRIVATE ArmParams.cpp ArmModel.cpp)
