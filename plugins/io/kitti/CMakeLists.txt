# sources.kitti and sinks.kitti_labels. The core is plain C++ with Eigen (no PCL).

add_library(pnlidar_kitti_core STATIC
  core/kitti_boxes.cpp
  core/kitti_calib.cpp
  core/kitti_labels.cpp
  core/kitti_truth.cpp
  core/kitti_velodyne.cpp)
target_include_directories(pnlidar_kitti_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_kitti_core PUBLIC Eigen3::Eigen pnlidar::geometry PRIVATE pnlidar::io_common)
pnlidar_core_library(pnlidar_kitti_core)

pnlidar_add_plugin(io_kitti
  SOURCES kitti_plugin.cpp kitti_source_stage.cpp kitti_label_sink_stage.cpp
  LIBRARIES pnlidar_kitti_core)

if(PNLIDAR_BUILD_TESTS)
  # The shared data sits beside the project and is never copied into it.
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  add_executable(kitti_core_test
    tests/kitti_boxes_test.cpp
    tests/kitti_files_test.cpp
    tests/kitti_real_data_test.cpp)
  target_link_libraries(kitti_core_test PRIVATE pnlidar_kitti_core pnlidar::headers GTest::gmock GTest::gtest_main)
  # The tests also reach the core's private headers (core/...).
  target_include_directories(kitti_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(kitti_core_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
  gtest_discover_tests(kitti_core_test DISCOVERY_TIMEOUT 60)

  add_executable(kitti_stage_test tests/kitti_stage_test.cpp)
  target_link_libraries(kitti_stage_test PRIVATE pnlidar::framework pnlidar_kitti_core GTest::gmock GTest::gtest_main)
  # The tests also reach the core's private headers (core/...).
  target_include_directories(kitti_stage_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(kitti_stage_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
  add_dependencies(kitti_stage_test pnlidar_io_kitti)
  gtest_discover_tests(kitti_stage_test DISCOVERY_TIMEOUT 60)
endif()
