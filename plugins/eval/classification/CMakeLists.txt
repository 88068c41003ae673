# eval.classification: detections scored against labelled boxes (paper Sec. 7.3.1).
pnlidar_require_opencv(imgproc imgcodecs)

# The scoring core, framework-free; other plugins (a learner's held-out evaluation) link it
# as pnlidar::classification_score.
add_library(pnlidar_classification_score STATIC
  core/classification_score.cpp core/precision_recall.cpp core/truth_rules.cpp)
add_library(pnlidar::classification_score ALIAS pnlidar_classification_score)
target_include_directories(pnlidar_classification_score PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_link_libraries(pnlidar_classification_score PRIVATE fmt::fmt)
pnlidar_core_library(pnlidar_classification_score)

# Framework-side helpers for the stages that score detections (this one, eval.learning).
add_library(pnlidar_classification_stage_support INTERFACE)
add_library(pnlidar::classification_stage_support ALIAS pnlidar_classification_stage_support)
target_include_directories(pnlidar_classification_stage_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/adapter")
target_link_libraries(pnlidar_classification_stage_support INTERFACE pnlidar_classification_score)

# The PNG drawing, kept apart so that the core needs no OpenCV.
add_library(pnlidar_classification_pr_plot STATIC plot/pr_plot.cpp)
target_include_directories(pnlidar_classification_pr_plot PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/plot")
target_link_libraries(pnlidar_classification_pr_plot
                      PUBLIC pnlidar_classification_score
                      PRIVATE pnlidar::opencv_imgproc pnlidar::opencv_imgcodecs)
pnlidar_core_library(pnlidar_classification_pr_plot)

pnlidar_add_plugin(eval_classification SOURCES classification_stage.cpp
                   LIBRARIES pnlidar_classification_stage_support pnlidar_classification_pr_plot)

if(PNLIDAR_BUILD_TESTS)
  add_executable(classification_score_test tests/classification_score_test.cpp tests/precision_recall_test.cpp
                 tests/truth_rules_test.cpp)
  target_link_libraries(classification_score_test PRIVATE pnlidar_classification_score GTest::gtest_main)
  gtest_discover_tests(classification_score_test DISCOVERY_TIMEOUT 60)

  add_executable(classification_pr_plot_test tests/pr_plot_test.cpp)
  target_link_libraries(classification_pr_plot_test PRIVATE pnlidar_classification_pr_plot
                        pnlidar::opencv_imgcodecs GTest::gtest_main)
  gtest_discover_tests(classification_pr_plot_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(classification_stage_test PLUGIN eval_classification
                          SOURCES tests/classification_stage_test.cpp
                          LIBRARIES pnlidar::opencv_imgcodecs)
endif()
