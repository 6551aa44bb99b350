# The physics and control core: Eigen, Bullet and NLopt (the tuner) only, no Qt.
add_library(slidingarm_core STATIC)
add_library(slidingarm::core ALIAS slidingarm_core)
slidingarm_target_settings(slidingarm_core)
# The core never reads errno: without it sqrt compiles to one instruction instead of a
# call guarded for negative arguments (the control step takes several per step).
target_compile_options(slidingarm_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
target_include_directories(slidingarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slidingarm_core
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::BULLET Boost::headers NLopt::nlopt)

# Each room lists its own sources.
add_subdirectory(params)
add_subdirectory(math)
add_subdirectory(dynamics)
add_subdirectory(fuzzy)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(run)
add_subdirectory(tune)
add_subdirectory(study)
