pnlidar_add_plugin(io_clusters SOURCES clusters_sink_stage.cpp)

if(PNLIDAR_BUILD_TESTS)
  add_executable(clusters_sink_test clusters_sink_test.cpp)
  target_link_libraries(clusters_sink_test PRIVATE pnlidar::framework GTest::gtest_main)
  add_dependencies(clusters_sink_test pnlidar_io_clusters)
  gtest_discover_tests(clusters_sink_test DISCOVERY_TIMEOUT 60)
endif()
