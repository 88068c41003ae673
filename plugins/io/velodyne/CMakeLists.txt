# Two sources of Velodyne VLP-16 / VLP-32C data: sources.pcap (libpcap) and sources.rosbag
# (our own bag reader; roslz4 and bz2 for compressed chunks). Each is skipped with a warning
# when its library is missing, so the tree still builds without it. The decoder core, the decoding parameters both share
# and the test support (synthetic packets, pnlidar_velodyne_testing) are in plugins/io/common/velodyne, where
# sources.ros uses them too.

# --- sources.pcap ---------------------------------------------------------------------------
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PNLIDAR_PCAP QUIET IMPORTED_TARGET libpcap)
endif()
if(PNLIDAR_PCAP_FOUND)
  # The pcap reader alone (framework-free); the fuzz target links it too.
  add_library(pnlidar_pcap_core STATIC core/velodyne_pcap.cpp)
  target_include_directories(pnlidar_pcap_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
  target_link_libraries(pnlidar_pcap_core PUBLIC pnlidar_velodyne_core PRIVATE PkgConfig::PNLIDAR_PCAP)
  pnlidar_core_library(pnlidar_pcap_core)
  pnlidar_add_plugin(io_pcap
    SOURCES pcap_source_stage.cpp
    LIBRARIES pnlidar_velodyne_stage pnlidar_pcap_core)
  if(PNLIDAR_BUILD_TESTS)
    add_executable(velodyne_pcap_test tests/pcap_source_test.cpp tests/pcap_writer.cpp)
    target_include_directories(velodyne_pcap_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    target_link_libraries(velodyne_pcap_test PRIVATE pnlidar::framework pnlidar_pcap_core pnlidar_velodyne_testing
                          PkgConfig::PNLIDAR_PCAP GTest::gtest_main)
    target_compile_definitions(velodyne_pcap_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${PNLIDAR_VELODYNE_DATA_DIR}")
    add_dependencies(velodyne_pcap_test pnlidar_io_pcap)
    gtest_discover_tests(velodyne_pcap_test DISCOVERY_TIMEOUT 60)
  endif()
else()
  message(WARNING "velodyne: libpcap not found (apt-get install libpcap-dev); sources.pcap is not built")
endif()

# --- sources.rosbag -------------------------------------------------------------------------
if(TARGET pnlidar_bag_codecs)
  # The bag reader alone (framework-free); the fuzz target links it too.
  add_library(pnlidar_rosbag_core STATIC core/ros1_bag.cpp core/ros1_bag_scan.cpp core/ros1_bag_records.cpp)
  target_include_directories(pnlidar_rosbag_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
  target_link_libraries(pnlidar_rosbag_core PUBLIC pnlidar_velodyne_core PRIVATE pnlidar_bag_codecs)
  pnlidar_core_library(pnlidar_rosbag_core)
  pnlidar_add_plugin(io_rosbag
    SOURCES rosbag_source_stage.cpp
    LIBRARIES pnlidar_velodyne_stage pnlidar_rosbag_core)
  # The tests write their bags with librosbag_storage.
  if(PNLIDAR_BUILD_TESTS AND NOT TARGET pnlidar_rosbag_storage)
    message(WARNING "velodyne: librosbag not usable (missing: ${PNLIDAR_ROSBAG_MISSING}); velodyne_rosbag_test is not built")
  elseif(PNLIDAR_BUILD_TESTS)
    add_executable(velodyne_rosbag_test tests/rosbag_source_test.cpp)
    target_link_libraries(velodyne_rosbag_test PRIVATE pnlidar::framework pnlidar_velodyne_testing
                          pnlidar_rosbag_storage GTest::gtest_main)
    target_compile_definitions(velodyne_rosbag_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${PNLIDAR_VELODYNE_DATA_DIR}")
    add_dependencies(velodyne_rosbag_test pnlidar_io_rosbag)
    if(TARGET pnlidar_io_pcap)
      # The real recording goes into a bag and must read back as sources.pcap reads it.
      target_link_libraries(velodyne_rosbag_test PRIVATE pnlidar_pcap_core)
      target_compile_definitions(velodyne_rosbag_test PRIVATE PNLIDAR_TEST_WITH_PCAP)
      add_dependencies(velodyne_rosbag_test pnlidar_io_pcap)
    endif()
    gtest_discover_tests(velodyne_rosbag_test DISCOVERY_TIMEOUT 60)
  endif()
else()
  message(WARNING "velodyne: roslz4 or bz2 not found (apt-get install libroslz4-dev libbz2-dev); "
                  "sources.rosbag is not built")
endif()
