# eval.tracking: CLEAR MOT scores of a tracker against the ground truth.
# The Hungarian matching is pnlidar::assignment (libs/assignment).
add_library(pnlidar_tracking_score STATIC core/clear_mot.cpp)
target_include_directories(pnlidar_tracking_score PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pnlidar_tracking_score PUBLIC pnlidar::assignment)
pnlidar_core_library(pnlidar_tracking_score)

pnlidar_add_plugin(eval_tracking SOURCES tracking_stage.cpp LIBRARIES pnlidar_tracking_score)

if(PNLIDAR_BUILD_TESTS)
  add_executable(tracking_core_test tests/clear_mot_test.cpp tests/floor_frames_test.cpp)
  target_link_libraries(tracking_core_test PRIVATE pnlidar_tracking_score GTest::gtest_main)
  gtest_discover_tests(tracking_core_test DISCOVERY_TIMEOUT 60)

  # The simulated-robot test renders scans with sources.simulator.
  pnlidar_add_plugin_test(tracking_eval_test PLUGIN eval_tracking
                          SOURCES tests/tracking_stage_test.cpp tests/simulated_tracking_test.cpp
                          LIBRARIES pnlidar_tracking_score USES io_simulator)
  target_compile_definitions(tracking_eval_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
