# eval.truth_stats: points per person by range band, from the ground truth.
pnlidar_add_plugin(eval_truth_stats SOURCES truth_stats_stage.cpp)
if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(truth_stats_test PLUGIN eval_truth_stats SOURCES tests/truth_stats_test.cpp)
  target_include_directories(truth_stats_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
endif()
