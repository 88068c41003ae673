# Detections scored against labelled boxes: matching by IoU, precision-recall, VOC AP by range
# band, and the truth rules (who counts as a person to find). eval.classification scores a
# run with it, eval.learning its held-out set after every round. Plain C++20.
add_library(pnlidar_classification_score STATIC
  src/classification_score.cpp src/precision_recall.cpp src/truth_rules.cpp)
add_library(pnlidar::classification_score ALIAS pnlidar_classification_score)
target_include_directories(pnlidar_classification_score PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(pnlidar_classification_score PRIVATE fmt::fmt)
pnlidar_core_library(pnlidar_classification_score)

if(PNLIDAR_BUILD_TESTS)
  add_executable(classification_score_test tests/classification_score_test.cpp tests/precision_recall_test.cpp
                 tests/truth_rules_test.cpp)
  target_link_libraries(classification_score_test PRIVATE pnlidar::classification_score GTest::gtest_main)
  gtest_discover_tests(classification_score_test DISCOVERY_TIMEOUT 60)
endif()
