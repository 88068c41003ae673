# Multi-target tracking speed: one steady-state frame (50 live tracks, 50 observations) per
# filter and association, the core alone and the trackers.ukf stage. Run:
#   taskset -c 1 build/bin/tracker_bench --benchmark_min_time=1
if(TARGET pnlidar::ukf_tracker_core AND TARGET pnlidar_trackers_ukf)
  add_executable(tracker_bench tracker_bench.cpp)
  target_link_libraries(tracker_bench PRIVATE pnlidar::ukf_tracker_core pnlidar::framework benchmark::benchmark)
  add_dependencies(tracker_bench pnlidar_trackers_ukf)
else()
  message(STATUS "pnlidar: tracker_bench needs the trackers/ukf plugin; not built")
endif()
