target_sources(slidingarm_core PRIVATE
  ArmParams.cpp
  Friction.cpp
  ArmModel.cpp
  Plant.cpp
  AnalyticPlant.cpp
  BulletPlant.cpp)
