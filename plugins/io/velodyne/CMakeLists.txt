# Velodyne VLP-16 / VLP-32C decoding (a framework-free core) and two sources on it:
# sources.pcap (libpcap) and sources.rosbag (Debian's librosbag_storage). Each source is
# skipped with a warning when its library is missing, so the tree still builds without it.

# --- the decoder core: plain C++ (yaml-cpp for calibration files only) --------------------
add_library(pnlidar_velodyne_core STATIC
  core/src/calibration.cpp
  core/src/calibration_yaml.cpp
  core/src/decoder.cpp
  core/src/frame_assembler.cpp
  core/src/packet.cpp
  core/src/pointcloud2.cpp
  core/src/pose_track.cpp
  core/src/ros1_messages.cpp
  core/src/udp_frame.cpp)
target_include_directories(pnlidar_velodyne_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
pnlidar_core_library(pnlidar_velodyne_core)
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(pnlidar_velodyne_core PRIVATE yaml-cpp::yaml-cpp)
else()
  target_link_libraries(pnlidar_velodyne_core PRIVATE yaml-cpp)
endif()

# Real recordings for the tests live outside the repository; tests skip when absent.
set(PNLIDAR_VELODYNE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
cmake_path(NORMAL_PATH PNLIDAR_VELODYNE_DATA_DIR)

if(PNLIDAR_BUILD_TESTS)
  add_executable(velodyne_core_test
    tests/calibration_test.cpp
    tests/decoder_test.cpp
    tests/frame_assembler_test.cpp
    tests/pose_track_test.cpp
    tests/robustness_test.cpp
    tests/ros1_messages_test.cpp
    tests/synthetic_packets.cpp
    tests/udp_frame_test.cpp)
  target_include_directories(velodyne_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  target_link_libraries(velodyne_core_test PRIVATE pnlidar_velodyne_core GTest::gtest_main)
  gtest_discover_tests(velodyne_core_test DISCOVERY_TIMEOUT 60)

  # Decoding nebula's ROS 2 test bags (sqlite3 + CDR) against its decoded PCDs: test-only.
  find_package(SQLite3 QUIET)
  if(SQLite3_FOUND)
    add_executable(velodyne_nebula_test tests/nebula_reference_test.cpp tests/ros2_bag_reader.cpp
                   tests/pcd_reader.cpp)
    target_include_directories(velodyne_nebula_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    target_link_libraries(velodyne_nebula_test PRIVATE pnlidar_velodyne_core SQLite::SQLite3 GTest::gtest_main)
    target_compile_definitions(velodyne_nebula_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${PNLIDAR_VELODYNE_DATA_DIR}")
    gtest_discover_tests(velodyne_nebula_test DISCOVERY_TIMEOUT 60)
  else()
    message(WARNING "velodyne: libsqlite3-dev not found; the nebula reference test is skipped")
  endif()
endif()

# --- sources.pcap ---------------------------------------------------------------------------
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PNLIDAR_PCAP QUIET IMPORTED_TARGET libpcap)
endif()
if(PNLIDAR_PCAP_FOUND)
  pnlidar_add_plugin(io_pcap
    SOURCES stages/pcap_source.cpp stages/decoding_params.cpp io/velodyne_pcap.cpp
    LIBRARIES pnlidar_velodyne_core PkgConfig::PNLIDAR_PCAP)
  if(PNLIDAR_BUILD_TESTS)
    add_executable(velodyne_pcap_test tests/pcap_source_test.cpp tests/pcap_writer.cpp
                   tests/synthetic_packets.cpp io/velodyne_pcap.cpp)
    target_include_directories(velodyne_pcap_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    target_link_libraries(velodyne_pcap_test PRIVATE pnlidar::framework pnlidar_velodyne_core
                          PkgConfig::PNLIDAR_PCAP GTest::gtest_main)
    target_compile_definitions(velodyne_pcap_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${PNLIDAR_VELODYNE_DATA_DIR}")
    add_dependencies(velodyne_pcap_test pnlidar_io_pcap)
    gtest_discover_tests(velodyne_pcap_test DISCOVERY_TIMEOUT 60)
  endif()
else()
  message(WARNING "velodyne: libpcap not found (apt-get install libpcap-dev); sources.pcap is not built")
endif()

# --- sources.rosbag -------------------------------------------------------------------------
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
foreach(_lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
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
  add_library(pnlidar_velodyne_rosbag INTERFACE)
  target_include_directories(pnlidar_velodyne_rosbag SYSTEM INTERFACE
    ${PNLIDAR_ROSBAG_INCLUDE} ${PNLIDAR_PLUGINLIB_INCLUDE} ${PNLIDAR_CLASS_LOADER_INCLUDE}
    ${PNLIDAR_RCUTILS_INCLUDE} ${PNLIDAR_RCPPUTILS_INCLUDE} ${PNLIDAR_AMENT_INDEX_INCLUDE})
  target_link_libraries(pnlidar_velodyne_rosbag INTERFACE ${_rosbag_libs})
  pnlidar_add_plugin(io_rosbag
    SOURCES stages/rosbag_source.cpp stages/decoding_params.cpp io/ros1_bag.cpp
    LIBRARIES pnlidar_velodyne_core pnlidar_velodyne_rosbag)
  if(PNLIDAR_BUILD_TESTS)
    add_executable(velodyne_rosbag_test tests/rosbag_source_test.cpp tests/synthetic_packets.cpp)
    target_include_directories(velodyne_rosbag_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    target_link_libraries(velodyne_rosbag_test PRIVATE pnlidar::framework pnlidar_velodyne_core
                          pnlidar_velodyne_rosbag GTest::gtest_main)
    target_compile_definitions(velodyne_rosbag_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${PNLIDAR_VELODYNE_DATA_DIR}")
    add_dependencies(velodyne_rosbag_test pnlidar_io_rosbag)
    if(TARGET pnlidar_io_pcap)
      # The real recording goes into a bag and must read back as sources.pcap reads it.
      target_sources(velodyne_rosbag_test PRIVATE io/velodyne_pcap.cpp)
      target_link_libraries(velodyne_rosbag_test PRIVATE PkgConfig::PNLIDAR_PCAP)
      target_compile_definitions(velodyne_rosbag_test PRIVATE PNLIDAR_TEST_WITH_PCAP)
      add_dependencies(velodyne_rosbag_test pnlidar_io_pcap)
    endif()
    gtest_discover_tests(velodyne_rosbag_test DISCOVERY_TIMEOUT 60)
  endif()
else()
  message(WARNING "velodyne: librosbag not usable (missing: ${_rosbag_missing}; apt-get install "
                  "librosbag-storage-dev); sources.rosbag is not built")
endif()
