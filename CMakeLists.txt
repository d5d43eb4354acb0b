# Starling: a SUMO co-simulation testbed for action-poisoning attacks on MARL driving.
cmake_minimum_required(VERSION 3.25)
project(starling VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(STARLING_WITH_TORCH "Build the LibTorch learning layer and `starling train`" ON)
option(STARLING_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STARLING_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(STARLING_BUILD_PYTHON "Build the Python package `starling` (python/, pybind11)" ON)

if(NOT DEFINED ENV{SUMO_HOME})
  set(ENV{SUMO_HOME} /usr/share/sumo)
endif()
find_package(SUMO REQUIRED PATHS $ENV{SUMO_HOME}/cmake NO_DEFAULT_PATH)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

# Project code is warning-free; dependencies' headers are included as SYSTEM.
set(STARLING_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Where the committed scenarios live, for tests and defaults.
set(STARLING_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The commit the binary was built from, recorded with every run: regenerated at every build.
add_custom_target(git_commit ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp)

add_subdirectory(src)
if(STARLING_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(STARLING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STARLING_BUILD_BENCH)
  add_subdirectory(bench)
endif()
