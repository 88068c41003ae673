# Ground removal and range-image clustering: each stage, each clusterer, and the pairs the
# paper compares (Table 4: run + GPF, depth + angle ground removal), on simulated VLP-16 and
# HDL-64E scans of the atrium. Run: build/bin/segmentation_bench (numbers in the plugins' READMEs).
set(_pnlidar_seg_plugins
  pnlidar_filters_ground_z pnlidar_filters_ground_gpf pnlidar_filters_ground_angle
  pnlidar_clustering_depth pnlidar_clustering_run pnlidar_filters_human_size)
set(_pnlidar_seg_ok TRUE)
foreach(_t IN LISTS _pnlidar_seg_plugins ITEMS pnlidar::simulator_core)
  if(NOT TARGET ${_t})
    set(_pnlidar_seg_ok FALSE)
  endif()
endforeach()
if(_pnlidar_seg_ok)
  add_executable(segmentation_bench segmentation_bench.cpp)
  target_link_libraries(segmentation_bench PRIVATE pnlidar::bench_timing pnlidar::simulator_testing
    pnlidar::framework pnlidar::simulator_core benchmark::benchmark
    pnlidar_depth_core pnlidar_run_core pnlidar_ground_angle_core pnlidar_ground_gpf_core pnlidar_ground_z_core)
  target_compile_definitions(segmentation_bench PRIVATE
    PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios"
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  add_dependencies(segmentation_bench ${_pnlidar_seg_plugins})
else()
  message(STATUS "pnlidar: segmentation_bench needs the ground, clustering and simulator plugins; not built")
endif()
