# Clustering speed: clustering.adaptive and clustering.euclidean, fast vs pcl, on simulated
# VLP-16 and HDL-64E scans and on the KITTI frames when the shared data is present.
if(TARGET pnlidar_clustering_pcl AND TARGET pnlidar::simulator_core)
  add_executable(clustering_bench clustering_bench.cpp)
  target_link_libraries(clustering_bench PRIVATE pnlidar::clustering_pcl pnlidar::simulator_core benchmark::benchmark)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)
  target_compile_definitions(clustering_bench PRIVATE
    PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios"
    PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
endif()

# clustering.refine next to the adaptive clusterer, on the same simulated scans.
if(TARGET pnlidar_refine_core AND TARGET pnlidar::simulator_core)
  add_executable(refine_bench refine_bench.cpp)
  target_link_libraries(refine_bench PRIVATE pnlidar::bench_timing pnlidar_refine_core pnlidar::simulator_core benchmark::benchmark)
  target_compile_definitions(refine_bench PRIVATE PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
