# pnlidar's built-in LiDAR simulator, framework-free: scenario parsing, scene and people
# models, ray casting. sources.simulator is its stage; the tests of several families render
# their scenes with it (pnlidar::simulator_testing). Usable on its own or through
# add_subdirectory().
cmake_minimum_required(VERSION 3.20)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
if(TARGET yaml-cpp::yaml-cpp)
  set(PNLIDAR_SIM_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(PNLIDAR_SIM_YAML_TARGET yaml-cpp)
endif()

add_library(pnlidar_simulator_core STATIC
  src/body.cpp
  src/crowd.cpp
  src/furniture.cpp
  src/geometry.cpp
  src/materials.cpp
  src/names.cpp
  src/path.cpp
  src/raycaster.cpp
  src/robot.cpp
  src/scenario_parser.cpp
  src/scenario_people.cpp
  src/scenario_world.cpp
  src/scene.cpp
  src/sensor.cpp
  src/simulator.cpp
  src/yaml_reader.cpp
)
add_library(pnlidar::simulator_core ALIAS pnlidar_simulator_core)
target_include_directories(pnlidar_simulator_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(pnlidar_simulator_core PUBLIC cxx_std_20)
# Linked into the plugin and test programs: position-independent, its symbols private.
set_target_properties(pnlidar_simulator_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(pnlidar_simulator_core PUBLIC Eigen3::Eigen PRIVATE ${PNLIDAR_SIM_YAML_TARGET})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # No fused multiply-add contraction: the same seed must give the same bits whether or not a
  # build targets an FMA-capable CPU.
  target_compile_options(pnlidar_simulator_core PRIVATE -Wall -Wextra -ffp-contract=off)
endif()

set(PNLIDAR_SIM_SCENARIO_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../pipelines/scenarios")
cmake_path(NORMAL_PATH PNLIDAR_SIM_SCENARIO_DIR)

if(NOT DEFINED BUILD_TESTING OR BUILD_TESTING)
  find_package(GTest)
  if(GTest_FOUND)
    include(GoogleTest)
    add_executable(simulator_core_test
      tests/allocation_test.cpp
      tests/determinism_test.cpp
      tests/geometry_test.cpp
      tests/idle_motion_test.cpp
      tests/ground_truth_test.cpp
      tests/path_test.cpp
      tests/scenario_test.cpp
      tests/scenario_files_test.cpp
      tests/sensor_test.cpp
      tests/test_support.cpp
    )
    # pnlidar/testing/allocation_counter.h is header-only: no framework to link.
    target_include_directories(simulator_core_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                               ${CMAKE_CURRENT_SOURCE_DIR}/../../framework/include)
    target_link_libraries(simulator_core_test PRIVATE pnlidar_simulator_core GTest::gtest_main)
    target_compile_definitions(simulator_core_test PRIVATE
      PNLIDAR_SIM_SCENARIO_DIR="${PNLIDAR_SIM_SCENARIO_DIR}")
    gtest_discover_tests(simulator_core_test DISCOVERY_TIMEOUT 30)
  endif()
endif()

# Test helpers on simulated scans for the plugins' tests (ground-removal rates, ...).
add_library(pnlidar_simulator_testing INTERFACE)
add_library(pnlidar::simulator_testing ALIAS pnlidar_simulator_testing)
target_include_directories(pnlidar_simulator_testing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/testing")
target_link_libraries(pnlidar_simulator_testing INTERFACE pnlidar::simulator_core)
