cmake_minimum_required(VERSION 3.18)
project(dfnf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DFNF_BUILD_TESTS "Build the Catch2 test suite" ON)
option(DFNF_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(DFNF_BUILD_LEARNING "Build the LibTorch learning layer" ON)

# Geometry layer: no Torch.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
# CGAL point-set functions run in parallel only with TBB (TOOLCHAIN.md).
find_package(TBB QUIET)
if(TBB_FOUND)
  include(CGAL_TBB_support)
endif()
# Learning layer.
if(DFNF_BUILD_LEARNING)
  find_package(Torch 1.13 REQUIRED)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(libdfnf)
add_subdirectory(train)
add_subdirectory(infer)

if(DFNF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DFNF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
