# filters.ground_gpf: Zermas et al. Ground Plane Fitting.
add_library(pnlidar_ground_gpf_core STATIC core/ground_plane_fit.cpp)
target_include_directories(pnlidar_ground_gpf_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_ground_gpf_core PRIVATE Eigen3::Eigen)
pnlidar_core_library(pnlidar_ground_gpf_core)

pnlidar_add_plugin(filters_ground_gpf SOURCES ground_gpf_stage.cpp LIBRARIES pnlidar_ground_gpf_core)

if(PNLIDAR_BUILD_TESTS)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  add_executable(ground_gpf_core_test tests/ground_plane_fit_test.cpp)
  target_link_libraries(ground_gpf_core_test PRIVATE pnlidar_ground_gpf_core GTest::gtest_main)
  gtest_discover_tests(ground_gpf_core_test DISCOVERY_TIMEOUT 60)

  # The chain test uses filters.ground_z and the real-data test sources.pcd.
  pnlidar_add_plugin_test(ground_gpf_stage_test PLUGIN filters_ground_gpf SOURCES tests/ground_gpf_stage_test.cpp
    LIBRARIES pnlidar::simulator_testing USES filters_ground_z io_pcd)
  target_compile_definitions(ground_gpf_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios"
    PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
endif()
