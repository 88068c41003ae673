# Velodyne packet decoding speed (packets/s, points/s).
if(TARGET pnlidar_velodyne_core)
  set(_velodyne "${PROJECT_SOURCE_DIR}/plugins/io/common/velodyne")
  add_executable(velodyne_bench velodyne_bench.cpp "${_velodyne}/tests/synthetic_packets.cpp")
  target_include_directories(velodyne_bench PRIVATE "${_velodyne}/tests")
  target_link_libraries(velodyne_bench PRIVATE pnlidar_velodyne_core benchmark::benchmark)
endif()
