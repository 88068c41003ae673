# eval.segmentation: a clusterer scored against labelled people (paper Table 4).
add_library(pnlidar_segmentation_score STATIC core/segmentation_score.cpp)
target_include_directories(pnlidar_segmentation_score PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
pnlidar_core_library(pnlidar_segmentation_score)

pnlidar_add_plugin(eval_segmentation SOURCES segmentation_stage.cpp LIBRARIES pnlidar_segmentation_score)

if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(segmentation_eval_test PLUGIN eval_segmentation
                          SOURCES tests/segmentation_score_test.cpp tests/segmentation_stage_test.cpp
                          LIBRARIES pnlidar_segmentation_score)
endif()
