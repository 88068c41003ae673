# Header-only helpers shared by the io plugins' cores (not a plugin).
add_library(pnlidar_io_common INTERFACE)
add_library(pnlidar::io_common ALIAS pnlidar_io_common)
target_include_directories(pnlidar_io_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
