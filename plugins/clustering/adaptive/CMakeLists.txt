# clustering.adaptive: the stage adapter over the shared cores in ../common.
pnlidar_add_plugin(clustering_adaptive
  SOURCES adaptive_stage.cpp
  LIBRARIES pnlidar::clustering_pcl
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../common/adapter")

if(PNLIDAR_BUILD_TESTS)
  add_executable(adaptive_stage_test tests/adaptive_stage_test.cpp)
  target_link_libraries(adaptive_stage_test PRIVATE pnlidar::framework GTest::gmock GTest::gtest_main)
  add_dependencies(adaptive_stage_test pnlidar_clustering_adaptive)
  gtest_discover_tests(adaptive_stage_test DISCOVERY_TIMEOUT 60)
endif()
