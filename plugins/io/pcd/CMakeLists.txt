# sources.pcd and sinks.pcd. PCL decodes PCD files; it is used by core/pcd_read.cpp only
# (and one interoperability test), never from a header.

# PCL's config searches every optional dependency of pcl_io (VTK, Qt, OpenNI, ...), prints
# a page about them and puts them all in PCL_LIBRARIES. Reading PCD files needs none of
# them, so they are not searched here (this directory only), and only pcl_io and
# pcl_common are linked. libpcl_io.so still loads VTK at run time: that is how Debian
# builds it.
foreach(_pcl_unused IN ITEMS VTK OpenNI OpenNI2 libusb)
  set(CMAKE_DISABLE_FIND_PACKAGE_${_pcl_unused} ON)
endforeach()
find_package(PCL 1.13 QUIET REQUIRED COMPONENTS common io)

add_library(pnlidar_pcd_core STATIC
  core/frame_names.cpp
  core/label_points.cpp
  core/lcas_labels.cpp
  core/pcd_header.cpp
  core/pcd_read.cpp
  core/pcd_write.cpp)
target_include_directories(pnlidar_pcd_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_pcd_core PRIVATE pcl_io pcl_common pnlidar::io_common)
pnlidar_core_library(pnlidar_pcd_core)

pnlidar_add_plugin(io_pcd
  SOURCES pcd_plugin.cpp pcd_source_stage.cpp pcd_sink_stage.cpp
  LIBRARIES pnlidar_pcd_core)

if(PNLIDAR_BUILD_TESTS)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  # The framework-free core alone.
  add_executable(pcd_core_test
    tests/frame_names_test.cpp
    tests/lcas_labels_test.cpp
    tests/pcd_header_test.cpp
    tests/pcd_read_write_test.cpp
    tests/pcd_pcl_interop_test.cpp)
  target_link_libraries(pcd_core_test PRIVATE pnlidar_pcd_core pnlidar::headers pcl_io pcl_common GTest::gmock GTest::gtest_main)
  # The tests also reach the core's private headers (core/...).
  target_include_directories(pcd_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(pcd_core_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
  gtest_discover_tests(pcd_core_test DISCOVERY_TIMEOUT 60)

  # The stages through the harness, loading the built plugin.
  add_executable(pcd_stage_test tests/pcd_stage_test.cpp)
  target_link_libraries(pcd_stage_test PRIVATE pnlidar::framework pnlidar_pcd_core GTest::gmock GTest::gtest_main)
  add_dependencies(pcd_stage_test pnlidar_io_pcd)
  gtest_discover_tests(pcd_stage_test DISCOVERY_TIMEOUT 60)
endif()
