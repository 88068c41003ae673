# clustering.euclidean: the stage adapter over the shared cores in ../common.
pnlidar_add_plugin(clustering_euclidean
  SOURCES euclidean_stage.cpp
  LIBRARIES pnlidar::clustering_pcl
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../common/adapter")

if(PNLIDAR_BUILD_TESTS)
  add_executable(euclidean_stage_test tests/euclidean_stage_test.cpp)
  target_link_libraries(euclidean_stage_test PRIVATE pnlidar::framework GTest::gmock GTest::gtest_main)
  add_dependencies(euclidean_stage_test pnlidar_clustering_euclidean)
  gtest_discover_tests(euclidean_stage_test DISCOVERY_TIMEOUT 60)
endif()
