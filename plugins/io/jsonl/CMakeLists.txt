# sinks.jsonl: any payload as one JSON line per frame.
pnlidar_add_plugin(io_jsonl SOURCES jsonl_sink_stage.cpp)
if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(jsonl_sink_test PLUGIN io_jsonl SOURCES tests/jsonl_sink_test.cpp)
endif()
