# eval.localization: the scans' pose error against the truth's sensor pose.
add_library(pnlidar_localization_eval_core INTERFACE)
target_include_directories(pnlidar_localization_eval_core INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pnlidar_localization_eval_core INTERFACE pnlidar::geometry)

pnlidar_add_plugin(eval_localization SOURCES localization_stage.cpp LIBRARIES pnlidar_localization_eval_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(localization_eval_core_test tests/pose_errors_test.cpp)
  target_link_libraries(localization_eval_core_test PRIVATE pnlidar_localization_eval_core GTest::gtest_main)
  gtest_discover_tests(localization_eval_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(localization_eval_stage_test PLUGIN eval_localization SOURCES tests/localization_stage_test.cpp)
endif()
