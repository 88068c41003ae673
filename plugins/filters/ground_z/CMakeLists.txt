# filters.ground_z: ground removal by a height band, as the authors' detector does it.
add_library(pnlidar_ground_z_core INTERFACE)
target_include_directories(pnlidar_ground_z_core INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/core")

pnlidar_add_plugin(filters_ground_z SOURCES ground_z_stage.cpp LIBRARIES pnlidar_ground_z_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(ground_z_core_test tests/z_pass_through_test.cpp)
  target_link_libraries(ground_z_core_test PRIVATE pnlidar_ground_z_core GTest::gtest_main)
  gtest_discover_tests(ground_z_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(ground_z_stage_test PLUGIN filters_ground_z SOURCES tests/ground_z_stage_test.cpp LIBRARIES pnlidar::simulator_testing)
  target_compile_definitions(ground_z_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
