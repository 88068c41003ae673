# learning.batch: gathers labelled samples, publishes a training set per round (Algorithm 1).

# The sample files themselves are libs/sample_files (pnlidar::sample_files).
add_library(pnlidar_batch_learning_core STATIC core/round_schedule.cpp)
target_include_directories(pnlidar_batch_learning_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
pnlidar_core_library(pnlidar_batch_learning_core)

pnlidar_add_plugin(learning_batch SOURCES batch_stage.cpp sample_recorder.cpp
                   LIBRARIES pnlidar_batch_learning_core pnlidar::sample_files)

if(PNLIDAR_BUILD_TESTS)
  add_executable(batch_learning_core_test tests/round_schedule_test.cpp)
  target_link_libraries(batch_learning_core_test PRIVATE pnlidar_batch_learning_core pnlidar::sample_files
                        GTest::gtest_main)
  gtest_discover_tests(batch_learning_core_test DISCOVERY_TIMEOUT 60)

  # A test-only stage that puts the published training set on a stream, for the stage test to read;
  # built next to the test, never installed.
  set(_batch_fixture_dir "${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
  pnlidar_add_plugin(learning_batch_fixture SOURCES tests/fixture_stages.cpp
                     OUTPUT_DIRECTORY "${_batch_fixture_dir}" NO_INSTALL)
  pnlidar_add_plugin_test(batch_learning_stage_test PLUGIN learning_batch
                          SOURCES tests/batch_stage_test.cpp tests/batch_resume_test.cpp tests/batch_validation_test.cpp
                          LIBRARIES pnlidar::sample_files)
  add_dependencies(batch_learning_stage_test pnlidar_learning_batch_fixture)
  target_compile_definitions(batch_learning_stage_test PRIVATE PNLIDAR_BATCH_FIXTURE_DIR="${_batch_fixture_dir}")

  # A whole learning pipeline stopped and resumed: needs the plugins of its other stages (built
  # before it when they are built at all; it skips without them).
  pnlidar_add_plugin_test(batch_learning_pipeline_test PLUGIN learning_batch SOURCES tests/resume_pipeline_test.cpp
    USES io_simulator filters_ground_z clustering_adaptive filters_human_size features_cluster experts_truth
         classifiers_svm)
  target_compile_definitions(batch_learning_pipeline_test PRIVATE
    PNLIDAR_LEARNING_PIPELINE="${CMAKE_CURRENT_SOURCE_DIR}/tests/learning_pipeline.yaml")
endif()
