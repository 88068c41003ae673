# filters.human_size: the paper's eq. (3) on cluster boxes.
add_library(pnlidar_human_size_core INTERFACE)
target_include_directories(pnlidar_human_size_core INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/core")

pnlidar_add_plugin(filters_human_size SOURCES human_size_stage.cpp LIBRARIES pnlidar_human_size_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(human_size_core_test tests/human_size_test.cpp)
  target_link_libraries(human_size_core_test PRIVATE pnlidar_human_size_core GTest::gtest_main)
  gtest_discover_tests(human_size_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(human_size_stage_test PLUGIN filters_human_size SOURCES tests/human_size_stage_test.cpp)
endif()
