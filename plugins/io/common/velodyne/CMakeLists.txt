# The Velodyne VLP-16 / VLP-32C decoder and ROS 1 message parsing: plain C++ (yaml-cpp for
# calibration files only), shared by the io plugins that read sensor data.
add_library(pnlidar_velodyne_core STATIC
  core/calibration.cpp
  core/calibration_yaml.cpp
  core/decoder.cpp
  core/frame_assembler.cpp
  core/packet.cpp
  core/pointcloud2.cpp
  core/pose_track.cpp
  core/ros1_messages.cpp
  core/udp_frame.cpp)
target_include_directories(pnlidar_velodyne_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
pnlidar_core_library(pnlidar_velodyne_core)
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(pnlidar_velodyne_core PRIVATE yaml-cpp::yaml-cpp)
else()
  target_link_libraries(pnlidar_velodyne_core PRIVATE yaml-cpp)
endif()

# The decoding parameters (model, calibration, range, cut, returns) every Velodyne source
# declares, and the copy of a decoded frame into a PointCloud: stage-side, on the framework.
add_library(pnlidar_velodyne_stage STATIC adapter/decoding_params.cpp)
target_include_directories(pnlidar_velodyne_stage PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/adapter")
target_link_libraries(pnlidar_velodyne_stage PUBLIC pnlidar::framework pnlidar_velodyne_core)
set_target_properties(pnlidar_velodyne_stage PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Synthetic packets and hand-serialized ROS 1 messages, for the tests and benchmarks of every
# reader (built only when one of them links it).
add_library(pnlidar_velodyne_testing STATIC EXCLUDE_FROM_ALL testing/synthetic_packets.cpp)
target_include_directories(pnlidar_velodyne_testing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/testing")
target_link_libraries(pnlidar_velodyne_testing PUBLIC pnlidar_velodyne_core)
pnlidar_core_library(pnlidar_velodyne_testing)

# Real recordings for the tests live outside the repository; tests skip when absent.
set(PNLIDAR_VELODYNE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
cmake_path(NORMAL_PATH PNLIDAR_VELODYNE_DATA_DIR)
set(PNLIDAR_VELODYNE_DATA_DIR "${PNLIDAR_VELODYNE_DATA_DIR}" CACHE INTERNAL "")

if(PNLIDAR_BUILD_TESTS)
  add_executable(velodyne_core_test
    tests/calibration_test.cpp
    tests/decoder_test.cpp
    tests/frame_assembler_test.cpp
    tests/pose_track_test.cpp
    tests/robustness_test.cpp
    tests/ros1_messages_test.cpp
    tests/udp_frame_test.cpp)
  target_link_libraries(velodyne_core_test PRIVATE pnlidar_velodyne_testing GTest::gtest_main)
  gtest_discover_tests(velodyne_core_test DISCOVERY_TIMEOUT 60)

  # Decoding nebula's ROS 2 test bags (sqlite3 + CDR) against its decoded PCDs: test-only.
  find_package(SQLite3 QUIET)
  if(SQLite3_FOUND)
    add_executable(velodyne_nebula_test tests/nebula_reference_test.cpp testing/ros2_bag_reader.cpp
                   testing/pcd_reader.cpp)
    target_include_directories(velodyne_nebula_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/testing")
    target_link_libraries(velodyne_nebula_test PRIVATE pnlidar_velodyne_core SQLite::SQLite3 GTest::gtest_main)
    target_compile_definitions(velodyne_nebula_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${PNLIDAR_VELODYNE_DATA_DIR}")
    gtest_discover_tests(velodyne_nebula_test DISCOVERY_TIMEOUT 60)
  else()
    message(WARNING "velodyne: libsqlite3-dev not found; the nebula reference test is skipped")
  endif()
endif()

# --- Debian's ROS 1 bag library ---------------------------------------------------------------
# Debian's rosbag_storage CMake config pulls in ament's Python machinery and its pkg-config
# file requires a pluginlib.pc that does not exist, so the pieces are found one by one.
# -Wl,-z,defs needs: rosbag_storage, roscpp_serialization, rostime, cpp_common, console_bridge.
find_path(PNLIDAR_ROSBAG_INCLUDE rosbag/bag.h)
find_path(PNLIDAR_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(PNLIDAR_CLASS_LOADER_INCLUDE class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_path(PNLIDAR_RCUTILS_INCLUDE rcutils/types.h PATH_SUFFIXES rcutils)
find_path(PNLIDAR_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(PNLIDAR_AMENT_INDEX_INCLUDE ament_index_cpp/get_resource.hpp PATH_SUFFIXES ament_index_cpp)
set(_rosbag_libs)
set(_rosbag_missing)
# roslz4 and bz2 are also the chunk codecs sources.rosbag reads bags with (see below).
foreach(_lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge roslz4 bz2)
  find_library(PNLIDAR_LIB_${_lib} ${_lib})
  if(PNLIDAR_LIB_${_lib})
    list(APPEND _rosbag_libs "${PNLIDAR_LIB_${_lib}}")
  else()
    list(APPEND _rosbag_missing ${_lib})
  endif()
endforeach()
foreach(_inc ROSBAG PLUGINLIB CLASS_LOADER RCUTILS RCPPUTILS AMENT_INDEX)
  if(NOT PNLIDAR_${_inc}_INCLUDE)
    list(APPEND _rosbag_missing "${_inc} headers")
  endif()
endforeach()
if(NOT _rosbag_missing)
  add_library(pnlidar_rosbag_storage INTERFACE)
  target_include_directories(pnlidar_rosbag_storage SYSTEM INTERFACE
    ${PNLIDAR_ROSBAG_INCLUDE} ${PNLIDAR_PLUGINLIB_INCLUDE} ${PNLIDAR_CLASS_LOADER_INCLUDE}
    ${PNLIDAR_RCUTILS_INCLUDE} ${PNLIDAR_RCPPUTILS_INCLUDE} ${PNLIDAR_AMENT_INDEX_INCLUDE})
  target_link_libraries(pnlidar_rosbag_storage INTERFACE ${_rosbag_libs})
else()
  set(PNLIDAR_ROSBAG_MISSING "${_rosbag_missing}" CACHE INTERNAL "")
endif()

# sources.rosbag reads bags with its own checked record reader: it needs only the codecs of
# compressed chunks (Debian's libroslz4-dev and libbz2-dev), not librosbag_storage.
find_path(PNLIDAR_ROSLZ4_INCLUDE roslz4/lz4s.h)
find_path(PNLIDAR_BZLIB_INCLUDE bzlib.h)
if(PNLIDAR_LIB_roslz4 AND PNLIDAR_LIB_bz2 AND PNLIDAR_ROSLZ4_INCLUDE AND PNLIDAR_BZLIB_INCLUDE)
  add_library(pnlidar_bag_codecs INTERFACE)
  target_include_directories(pnlidar_bag_codecs SYSTEM INTERFACE ${PNLIDAR_ROSLZ4_INCLUDE} ${PNLIDAR_BZLIB_INCLUDE})
  target_link_libraries(pnlidar_bag_codecs INTERFACE ${PNLIDAR_LIB_roslz4} ${PNLIDAR_LIB_bz2})
endif()
