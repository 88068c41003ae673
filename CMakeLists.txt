cmake_minimum_required(VERSION 3.25)
project(pnlidar VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Online learning of 3D LiDAR human detection, as a plugin pipeline framework")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PNLIDAR_BUILD_TESTS "Build the test suite" ON)
option(PNLIDAR_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# One layout for the build tree and the install tree, so that the framework finds its
# built-in plugins relative to its own library in both: <prefix>/lib/pnlidar/plugins.
set(PNLIDAR_PLUGIN_SUBDIR "pnlidar/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(PNLIDAR_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PNLIDAR_PLUGIN_SUBDIR}")
set(PNLIDAR_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/${PNLIDAR_PLUGIN_SUBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS headers)

include(PnlidarSanitize)
include(PnlidarPlugin)
include(PnlidarMachineLearning)
include(PnlidarRos)

# Before the plugins: each plugin folder registers its own tests.
if(PNLIDAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(framework)
add_subdirectory(tools/pnlidar)
add_subdirectory(plugins)
if(PNLIDAR_ROS_FOUND)
  add_subdirectory(tools/pnlidar_ros)
endif()
if(PNLIDAR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PNLIDAR_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "pnlidar: Google Benchmark not found; benchmarks are not built")
  endif()
endif()

include(PnlidarPackage)
