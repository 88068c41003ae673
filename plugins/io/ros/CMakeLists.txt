# ROS 1: sources.ros and sinks.ros (the live plugin, on roscpp and tf2_ros), and sinks.rosbag
# (a plugin of its own on librosbag_storage, so writing bags needs no ROS client). Built when
# cmake/PnlidarRos.cmake finds Debian's ROS 1 packages.
if(NOT PNLIDAR_ROS_FOUND)
  return()
endif()

# The ROS side is C++17: ROS 1's generated message headers use std::allocator<void>::rebind,
# gone in C++20. core/*.cpp include ROS and are built as C++17 behind plain C++17 headers; the
# stages, on the C++20 framework, use only those headers.
function(pnlidar_ros_core_library target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
endfunction()

# Messages: clouds, markers, bags (no ROS client: sinks.rosbag needs no roscpp).
add_library(pnlidar_ros_messages_core STATIC core/cloud_message.cpp core/markers.cpp core/bag_writer.cpp)
pnlidar_ros_core_library(pnlidar_ros_messages_core)
target_link_libraries(pnlidar_ros_messages_core PUBLIC ${PNLIDAR_LIB_rostime} ${PNLIDAR_LIB_cpp_common}
                      ${PNLIDAR_LIB_roscpp_serialization})
if(TARGET pnlidar_rosbag_storage)
  target_link_libraries(pnlidar_ros_messages_core PUBLIC pnlidar_rosbag_storage)
endif()

# The ROS client: raw subscriptions, one client per process, publishers, poses from odometry or tf.
add_library(pnlidar_ros_live_core STATIC core/raw_subscriber.cpp core/ros_session.cpp core/pose_source.cpp
            core/cloud_publisher.cpp core/marker_publisher.cpp)
pnlidar_ros_core_library(pnlidar_ros_live_core)
target_link_libraries(pnlidar_ros_live_core PUBLIC pnlidar_ros_messages_core PkgConfig::PNLIDAR_TF2_ROS
                      PkgConfig::PNLIDAR_ROSCPP PRIVATE fmt::fmt)
# The Velodyne core's pose track is plain C++17; it is compiled in here, since linking the core
# would carry its C++20 requirement onto this library.
set(_velodyne "${PROJECT_SOURCE_DIR}/plugins/io/common/velodyne")
target_sources(pnlidar_ros_live_core PRIVATE "${_velodyne}/core/pose_track.cpp")
target_include_directories(pnlidar_ros_live_core PUBLIC "${_velodyne}/include")

pnlidar_add_plugin(io_ros
  SOURCES ros_plugin.cpp ros_source_stage.cpp ros_sink_stage.cpp live_decoder.cpp
  LIBRARIES pnlidar_ros_live_core pnlidar_velodyne_stage)

if(TARGET pnlidar_rosbag_storage)
  pnlidar_add_plugin(io_rosbag_writer
    SOURCES bag_plugin.cpp rosbag_sink_stage.cpp
    LIBRARIES pnlidar_ros_messages_core)
endif()

if(PNLIDAR_BUILD_TESTS)
  add_executable(ros_core_test tests/latest_slot_test.cpp tests/markers_test.cpp tests/cloud_message_test.cpp)
  set_target_properties(ros_core_test PROPERTIES CXX_STANDARD 17)
  target_link_libraries(ros_core_test PRIVATE pnlidar_ros_messages_core GTest::gtest_main)
  gtest_discover_tests(ros_core_test DISCOVERY_TIMEOUT 60)
  add_executable(ros_cloud_roundtrip_test tests/cloud_roundtrip_test.cpp)
  target_link_libraries(ros_cloud_roundtrip_test PRIVATE pnlidar_ros_messages_core pnlidar_velodyne_core
                        GTest::gtest_main)
  gtest_discover_tests(ros_cloud_roundtrip_test DISCOVERY_TIMEOUT 60)
  add_executable(ros_live_decoder_test tests/live_decoder_test.cpp live_decoder.cpp)
  target_include_directories(ros_live_decoder_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(ros_live_decoder_test PRIVATE pnlidar_velodyne_stage pnlidar_velodyne_testing pnlidar_ros_messages_core
                        GTest::gtest_main)
  gtest_discover_tests(ros_live_decoder_test DISCOVERY_TIMEOUT 60)
endif()

if(PNLIDAR_BUILD_TESTS)
  # The live test: a real roscore, the node, rosbag play of a bag pnlidar simulated, and this
  # probe listening to what comes out.
  add_executable(ros_probe tests/ros_probe.cpp)
  set_target_properties(ros_probe PROPERTIES CXX_STANDARD 17)
  target_link_libraries(ros_probe PRIVATE pnlidar_ros_live_core)
  add_executable(ros_feed tests/ros_feed.cpp)
  set_target_properties(ros_feed PROPERTIES CXX_STANDARD 17)
  target_link_libraries(ros_feed PRIVATE pnlidar_ros_live_core)
  if(TARGET pnlidar_io_rosbag_writer)
    add_test(NAME ros_node_test
             COMMAND bash "${PROJECT_SOURCE_DIR}/tests/ros/ros_node_test.sh" "$<TARGET_FILE:pnlidar>"
                     "$<TARGET_FILE:pnlidar_ros>" "$<TARGET_FILE:ros_probe>" "$<TARGET_FILE:ros_feed>"
                     "${CMAKE_BINARY_DIR}/ros")
    set_tests_properties(ros_node_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 RUN_SERIAL TRUE)
    if(PNLIDAR_SANITIZE MATCHES "thread")
      # Debian's roscpp is built without TSan: messages pass between its threads through
      # boost::shared_ptr counts TSan cannot see, and every free of one is reported as a race
      # (over 130 reports a run, all on roscpp's message memory; docs/reliability.md).
      set_tests_properties(ros_node_test PROPERTIES DISABLED TRUE)
      message(STATUS "ros: ros_node_test is disabled under TSan (roscpp is not instrumented)")
    endif()
  endif()
  if(TARGET pnlidar_io_rosbag_writer)  # sources.rosbag is built where the writer is (the same Debian packages)
    # simulate -> bag -> sources.rosbag: the scans and the /tf poses come back (no master needed).
    add_test(NAME ros_bag_roundtrip_test
             COMMAND bash "${PROJECT_SOURCE_DIR}/tests/ros/bag_roundtrip_test.sh" "$<TARGET_FILE:pnlidar>")
    set_tests_properties(ros_bag_roundtrip_test PROPERTIES TIMEOUT 300)
  endif()
endif()

pnlidar_scale_test_timeouts()
