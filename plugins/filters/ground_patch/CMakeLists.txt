# filters.ground_patch: local-plane ground removal on a concentric zone model (Patchwork-style).
add_library(pnlidar_ground_patch_core STATIC core/patch_ground.cpp)
target_include_directories(pnlidar_ground_patch_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_ground_patch_core PRIVATE Eigen3::Eigen)
pnlidar_core_library(pnlidar_ground_patch_core)

pnlidar_add_plugin(filters_ground_patch SOURCES ground_patch_stage.cpp LIBRARIES pnlidar_ground_patch_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(ground_patch_core_test tests/patch_ground_test.cpp)
  target_link_libraries(ground_patch_core_test PRIVATE pnlidar_ground_patch_core GTest::gtest_main)
  gtest_discover_tests(ground_patch_core_test DISCOVERY_TIMEOUT 60)

  # The chain test uses filters.ground_z.
  pnlidar_add_plugin_test(ground_patch_stage_test PLUGIN filters_ground_patch SOURCES tests/ground_patch_stage_test.cpp
    LIBRARIES pnlidar::simulator_testing USES filters_ground_z)
  target_compile_definitions(ground_patch_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
