# sinks.tracks: tracks as MOTChallenge and KITTI-tracking text. The core formats lines.
add_library(pnlidar_track_formats_core STATIC core/track_formats.cpp)
target_include_directories(pnlidar_track_formats_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
pnlidar_core_library(pnlidar_track_formats_core)

pnlidar_add_plugin(io_tracks SOURCES tracks_sink_stage.cpp LIBRARIES pnlidar_track_formats_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(track_formats_core_test tests/track_formats_test.cpp)
  target_link_libraries(track_formats_core_test PRIVATE pnlidar_track_formats_core GTest::gtest_main)
  gtest_discover_tests(track_formats_core_test DISCOVERY_TIMEOUT 60)
  pnlidar_add_plugin_test(tracks_sink_test PLUGIN io_tracks SOURCES tests/tracks_sink_test.cpp)
endif()
