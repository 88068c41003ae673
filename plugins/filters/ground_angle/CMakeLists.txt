# filters.ground_angle: Bogoslavskyi & Stachniss range-image ground removal, on the range
# image of libs/range_image.

add_library(pnlidar_ground_angle_core STATIC core/angle_ground.cpp)
target_include_directories(pnlidar_ground_angle_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_ground_angle_core PUBLIC pnlidar::range_image)
target_compile_options(pnlidar_ground_angle_core PRIVATE -Wall -Wextra -fno-math-errno -fno-trapping-math)
pnlidar_core_library(pnlidar_ground_angle_core)

pnlidar_add_plugin(filters_ground_angle SOURCES ground_angle_stage.cpp LIBRARIES pnlidar_ground_angle_core)

if(PNLIDAR_BUILD_TESTS)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  add_executable(ground_angle_core_test tests/angle_ground_test.cpp)
  target_link_libraries(ground_angle_core_test PRIVATE pnlidar_ground_angle_core GTest::gtest_main)
  gtest_discover_tests(ground_angle_core_test DISCOVERY_TIMEOUT 60)

  # The chain test uses filters.ground_z and the real-data test sources.pcd.
  pnlidar_add_plugin_test(ground_angle_stage_test PLUGIN filters_ground_angle SOURCES tests/ground_angle_stage_test.cpp
    LIBRARIES pnlidar::simulator_testing USES filters_ground_z io_pcd)
  target_compile_definitions(ground_angle_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios"
    PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
endif()
