# What the evaluators that score detections share on the framework side (eval.classification,
# eval.learning): reading a frame's detections and truth into libs/scoring's types. Not a
# plugin: one header-only target.
add_library(pnlidar_classification_stage_support INTERFACE)
add_library(pnlidar::classification_stage_support ALIAS pnlidar_classification_stage_support)
target_include_directories(pnlidar_classification_stage_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/adapter")
target_link_libraries(pnlidar_classification_stage_support INTERFACE pnlidar::classification_score)
