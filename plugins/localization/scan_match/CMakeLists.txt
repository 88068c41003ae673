# localization.scan_match: scan-to-map matching that corrects odometry drift.
add_library(pnlidar_scan_match_core STATIC core/scan_matcher.cpp)
target_include_directories(pnlidar_scan_match_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pnlidar_scan_match_core PUBLIC pnlidar::geometry PRIVATE Eigen3::Eigen)
pnlidar_core_library(pnlidar_scan_match_core)

pnlidar_add_plugin(localization_scan_match SOURCES scan_match_stage.cpp LIBRARIES pnlidar_scan_match_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(scan_match_core_test tests/scan_matcher_test.cpp)
  target_link_libraries(scan_match_core_test PRIVATE pnlidar_scan_match_core GTest::gtest_main)
  gtest_discover_tests(scan_match_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(scan_match_stage_test PLUGIN localization_scan_match SOURCES tests/scan_match_stage_test.cpp
                          LIBRARIES pnlidar::simulator_testing USES io_simulator)
  target_compile_definitions(scan_match_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
