cmake_minimum_required(VERSION 3.25)
project(slidingarm
  VERSION 0.1.0
  DESCRIPTION "Type-2 fuzzy nonsingular fast terminal sliding mode control of a two-link arm"
  LANGUAGES CXX)

include(cmake/SlidingarmOptions.cmake)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Boost.Math, header-only: the beta quantiles of core/math/ClopperPearson.cpp
find_package(Boost 1.74 REQUIRED CONFIG)
# Double-precision Bullet: the pkg-config module carries both the
# BT_USE_DOUBLE_PRECISION define and the *-float64 libraries, so they cannot
# be mixed up (docs/model.md §2).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# The tuner's optimiser (core/tune): NLopt's CMake package, NLopt::nlopt.
find_package(NLopt 2.7 REQUIRED CONFIG)

add_subdirectory(core)

if(SLIDINGARM_BUILD_APP)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Test Concurrent)
  qt_standard_project_setup()
  add_subdirectory(io)
  add_subdirectory(ui)
  add_subdirectory(app)
  add_subdirectory(python)
  add_subdirectory(packaging)
endif()

if(SLIDINGARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
