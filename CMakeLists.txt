# footfall: contact model fusion for event-based locomotion (Bledt et al., ICRA 2018).
# One library target per top-level folder; dependencies flow one way:
#   estimator (Eigen only)  <-  model (Simbody, SUNDIALS, urdfdom)  <-  control  <-  scenarios (CLI)
#   fmu wraps estimator only.
cmake_minimum_required(VERSION 3.22)
project(footfall VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTFALL_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(FOOTFALL_BUILD_TESTS "Build the tests and benchmarks" ON)
option(FOOTFALL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; see .ci/fuzz.sh)" OFF)

# C++20 everywhere. Set per target through footfall_options (after any package that
# tries to force an older standard, e.g. simbody.pc's -std=c++11).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_library(footfall_options INTERFACE)
target_compile_features(footfall_options INTERFACE cxx_std_20)
target_compile_options(footfall_options INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${FOOTFALL_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Absolute path of the embedded robot and other data, for programs and tests.
set(FOOTFALL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(estimator)
add_subdirectory(model)
foreach(dir control fmu scenarios)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(FOOTFALL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FOOTFALL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
