target_sources(slidingarm_core PRIVATE
  Actuator.cpp
  Disturbance.cpp
  Sensor.cpp
  LiveSettings.cpp
  MetricBound.cpp
  Metrics.cpp
  Reference.cpp
  Scenario.cpp
  Simulation.cpp
  SnapshotLog.cpp
  ScenarioDifference.cpp
  FieldPath.cpp
  FieldValue.cpp)
