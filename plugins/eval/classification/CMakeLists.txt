# eval.classification: detections scored against labelled boxes (paper Sec. 7.3.1).
pnlidar_require_opencv(imgproc imgcodecs)

# The scoring is libs/scoring (pnlidar::classification_score); the framework-side helpers this
# stage shares with eval.learning are ../common (pnlidar::classification_stage_support).

# The PNG drawing, kept apart so that the core needs no OpenCV.
add_library(pnlidar_classification_pr_plot STATIC core/pr_plot.cpp)
target_include_directories(pnlidar_classification_pr_plot PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_link_libraries(pnlidar_classification_pr_plot
                      PUBLIC pnlidar::classification_score
                      PRIVATE pnlidar::opencv_imgproc pnlidar::opencv_imgcodecs)
pnlidar_core_library(pnlidar_classification_pr_plot)

pnlidar_add_plugin(eval_classification SOURCES classification_stage.cpp
                   LIBRARIES pnlidar::classification_stage_support pnlidar_classification_pr_plot)

if(PNLIDAR_BUILD_TESTS)
  add_executable(classification_pr_plot_test tests/pr_plot_test.cpp)
  target_link_libraries(classification_pr_plot_test PRIVATE pnlidar_classification_pr_plot
                        pnlidar::opencv_imgcodecs GTest::gtest_main)
  gtest_discover_tests(classification_pr_plot_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(classification_stage_test PLUGIN eval_classification
                          SOURCES tests/classification_stage_test.cpp
                          LIBRARIES pnlidar::opencv_imgcodecs)
endif()
