pnlidar_add_plugin(io_jsonl SOURCES jsonl_sink_stage.cpp)

if(PNLIDAR_BUILD_TESTS)
  add_executable(jsonl_sink_test jsonl_sink_test.cpp)
  target_link_libraries(jsonl_sink_test PRIVATE pnlidar::framework GTest::gtest_main)
  add_dependencies(jsonl_sink_test pnlidar_io_jsonl)
  gtest_discover_tests(jsonl_sink_test DISCOVERY_TIMEOUT 60)
endif()
