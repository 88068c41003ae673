# features.cluster: the cluster features f1..f10 of Yan et al. 2020 (Table 1).
#
# core/ is plain C++ (no framework, no Eigen, no PCL): the library pnlidar::cluster_features_core,
# which other plugins may link to compute the same rows.
add_library(pnlidar_cluster_features_core STATIC
  core/feature_set.cpp
  core/cluster_features.cpp
  core/plane_histograms.cpp
  core/slices.cpp)
add_library(pnlidar::cluster_features_core ALIAS pnlidar_cluster_features_core)
target_include_directories(pnlidar_cluster_features_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
pnlidar_core_library(pnlidar_cluster_features_core)

pnlidar_add_plugin(features_cluster SOURCES cluster_stage.cpp LIBRARIES pnlidar::cluster_features_core)

if(PNLIDAR_BUILD_TESTS)
  # The core alone: hand-computed values on tiny clusters, invariance to the bearing,
  # degenerate clusters, and a simulated person against a simulated wall.
  add_executable(cluster_features_core_test
    tests/feature_set_test.cpp
    tests/shape_features_test.cpp
    tests/histogram_slice_features_test.cpp
    tests/invariance_test.cpp
    tests/simulated_clusters_test.cpp)
  target_include_directories(cluster_features_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  target_link_libraries(cluster_features_core_test PRIVATE
    pnlidar::cluster_features_core pnlidar::simulator_core pnlidar::headers GTest::gmock GTest::gtest_main)
  target_compile_definitions(cluster_features_core_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  gtest_discover_tests(cluster_features_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(cluster_features_stage_test PLUGIN features_cluster SOURCES tests/cluster_stage_test.cpp)
  target_include_directories(cluster_features_stage_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
endif()
