target_sources(slidingarm_core PRIVATE
  ComputedTorque.cpp
  Controller.cpp
  ControlParams.cpp
  ControllerRegistry.cpp
  SurfaceCurve.cpp
  FiniteTimeBound.cpp
  Fsmc.cpp
  LinearSurfaceSmc.cpp
  ModelBasedController.cpp
  Nftsmc.cpp
  Ntsmc.cpp
  ReachingLaw.cpp
  Smc.cpp
  Sta.cpp
  SuperTwisting.cpp
  SwitchingFunction.cpp
  Tsmc.cpp)
