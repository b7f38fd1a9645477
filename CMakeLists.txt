cmake_minimum_required(VERSION 3.25)
project(grounded VERSION 0.1.0 LANGUAGES CXX C)

# Why these settings: C++20 everywhere; no FMA contraction so that the
# simulation and the numeric kernels give the same bits on every machine and
# thread count (DESIGN.md "Determinism").
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_compile_options(-ffp-contract=off -Wall -Wextra)

option(GROUNDED_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GROUNDED_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(GROUNDED_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(GROUNDED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting glibc's 16-byte malloc alignment under ASan and pads its own blocks, but
  # Orocos KDL (built without ASan) allocates Eigen vectors with plain malloc: a JntArray resized
  # by our inline Eigen code and allocated inside KDL was freed with the wrong convention. Keep the
  # convention of the libraries we link (true on x86-64 and arm64 glibc).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(GroundedDependencies)
include(GroundedHelpers)

if(GROUNDED_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

# Arrows point down only: cli -> nodes/hal -> sim -> engine.
add_subdirectory(engine)
add_subdirectory(sim)
add_subdirectory(nodes)
add_subdirectory(hal)
add_subdirectory(cli)
if(GROUNDED_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GROUNDED_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(GroundedInstall)
