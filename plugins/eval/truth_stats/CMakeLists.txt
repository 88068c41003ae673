pnlidar_add_plugin(eval_truth_stats SOURCES truth_stats_stage.cpp)

if(PNLIDAR_BUILD_TESTS)
  add_executable(truth_stats_test truth_stats_test.cpp)
  target_include_directories(truth_stats_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(truth_stats_test PRIVATE pnlidar::framework GTest::gtest_main)
  add_dependencies(truth_stats_test pnlidar_eval_truth_stats)
  gtest_discover_tests(truth_stats_test DISCOVERY_TIMEOUT 60)
endif()
