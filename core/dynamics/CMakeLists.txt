target_sources(slidingarm_core PRIVATE
  ArmParams.cpp
  ArmModel.cpp
  Plant.cpp
  AnalyticPlant.cpp
  BulletPlant.cpp)
