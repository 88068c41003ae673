# Ground removal on its own: filters.ground_patch against the other ground stages, for speed
# (ground_bench, Google Benchmark) and for quality against the simulator's per-point truth
# (ground_quality, a table). Numbers and the machine: docs/ground_removal.md.
set(_pnlidar_ground_plugins
  pnlidar_filters_ground_patch pnlidar_filters_ground_z pnlidar_filters_ground_gpf pnlidar_filters_ground_angle)
set(_pnlidar_ground_ok TRUE)
foreach(_t IN LISTS _pnlidar_ground_plugins ITEMS pnlidar::simulator_core pnlidar_ground_patch_core)
  if(NOT TARGET ${_t})
    set(_pnlidar_ground_ok FALSE)
  endif()
endforeach()
if(_pnlidar_ground_ok)
  add_executable(ground_bench ground_bench.cpp)
  target_link_libraries(ground_bench PRIVATE pnlidar::bench_timing pnlidar::simulator_testing
    pnlidar::framework pnlidar::simulator_core benchmark::benchmark pnlidar_ground_patch_core)
  target_compile_definitions(ground_bench PRIVATE PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios"
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  add_dependencies(ground_bench ${_pnlidar_ground_plugins})

  add_executable(ground_quality ground_quality.cpp)
  target_link_libraries(ground_quality PRIVATE pnlidar::framework pnlidar::simulator_core)
  target_compile_definitions(ground_quality PRIVATE PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  add_dependencies(ground_quality ${_pnlidar_ground_plugins})
else()
  message(STATUS "pnlidar: ground_bench needs the ground and simulator plugins; not built")
endif()
