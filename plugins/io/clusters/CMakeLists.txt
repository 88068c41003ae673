# sinks.clusters: each frame's clusters to files.
pnlidar_add_plugin(io_clusters SOURCES clusters_sink_stage.cpp)
if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(clusters_sink_test PLUGIN io_clusters SOURCES tests/clusters_sink_test.cpp)
endif()
