# Speed targets are shown here, never by timed unit tests. Results and the machine they
# came from are in docs/benchmarks.md. Run: build/bin/<name> --benchmark_min_time=2
if(TARGET pnlidar::simulator_core)
  add_executable(simulator_bench simulator_bench.cpp)
  target_link_libraries(simulator_bench PRIVATE pnlidar::simulator_core benchmark::benchmark)
  target_compile_definitions(simulator_bench PRIVATE
    PNLIDAR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()

# What the benchmarks share (common/bench_timing.h: thread CPU time, percentiles, the timing
# loop), header-only.
add_library(pnlidar_bench_timing INTERFACE)
add_library(pnlidar::bench_timing ALIAS pnlidar_bench_timing)
target_include_directories(pnlidar_bench_timing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(pnlidar_bench_timing INTERFACE benchmark::benchmark pnlidar::framework)

# Each further benchmark family is a subfolder with its own CMakeLists.txt.
file(GLOB _pnlidar_bench_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT _pnlidar_bench_lists)
foreach(_list IN LISTS _pnlidar_bench_lists)
  get_filename_component(_dir "${_list}" DIRECTORY)
  add_subdirectory("${_dir}")
endforeach()
