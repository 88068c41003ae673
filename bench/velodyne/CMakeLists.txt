# Velodyne packet decoding speed (packets/s, points/s).
if(TARGET pnlidar_velodyne_testing)
  add_executable(velodyne_bench velodyne_bench.cpp)
  target_link_libraries(velodyne_bench PRIVATE pnlidar_velodyne_testing benchmark::benchmark)
endif()
