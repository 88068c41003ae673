# Feature extraction speed: features.cluster's core (the paper's set and f1..f10) and the
# stage through StageHarness, on the clusters of simulated VLP-16 atrium scans.
# Run: taskset -c 1 build/bin/features_bench --benchmark_min_time=0.5
if(TARGET pnlidar::cluster_features_core AND TARGET pnlidar::clustering_core AND TARGET pnlidar::simulator_core
   AND TARGET pnlidar_features_cluster)
  add_executable(features_bench features_bench.cpp)
  target_link_libraries(features_bench PRIVATE
    pnlidar::framework pnlidar::cluster_features_core pnlidar::clustering_core pnlidar::simulator_core
    benchmark::benchmark)
  target_compile_definitions(features_bench PRIVATE
    PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  add_dependencies(features_bench pnlidar_features_cluster)
else()
  message(STATUS "pnlidar: features_bench needs features/cluster, clustering/common and io/simulator; not built")
endif()
