# Speed targets are shown here, never by timed unit tests. Results and the machine they
# came from are in docs/benchmarks.md. Run: build/bin/<name> --benchmark_min_time=2
if(TARGET pnlidar::simulator_core)
  add_executable(simulator_bench simulator_bench.cpp)
  target_link_libraries(simulator_bench PRIVATE pnlidar::simulator_core benchmark::benchmark)
  target_compile_definitions(simulator_bench PRIVATE
    PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
