# sinks.samples: labelled samples to LIBSVM-format files, through pnlidar::sample_files
# (plugins/learning/batch), the format's one implementation.
pnlidar_add_plugin(io_samples SOURCES samples_sink_stage.cpp LIBRARIES pnlidar::sample_files)

if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(samples_sink_test PLUGIN io_samples SOURCES tests/samples_sink_test.cpp
                          LIBRARIES pnlidar::sample_files)
endif()
