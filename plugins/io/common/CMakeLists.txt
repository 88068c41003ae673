# Code the io plugins share (not a plugin): header-only text helpers, the Velodyne decoder
# core (sources.pcap, sources.rosbag and sources.ros decode packets and PointCloud2 with it)
# with the decoding parameters their stages share, and Debian's ROS 1 bag library found
# piece by piece.
add_library(pnlidar_io_common INTERFACE)
add_library(pnlidar::io_common ALIAS pnlidar_io_common)
target_include_directories(pnlidar_io_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")

add_subdirectory(velodyne)
