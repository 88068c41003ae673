# experts.truth: training samples labelled from ground truth.
add_library(pnlidar_truth_expert_core STATIC core/truth_labels.cpp core/sample_picker.cpp)
target_include_directories(pnlidar_truth_expert_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
pnlidar_core_library(pnlidar_truth_expert_core)

pnlidar_add_plugin(experts_truth SOURCES truth_stage.cpp LIBRARIES pnlidar_truth_expert_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(truth_expert_core_test tests/truth_labels_test.cpp tests/sample_picker_test.cpp)
  target_link_libraries(truth_expert_core_test PRIVATE pnlidar_truth_expert_core GTest::gtest_main)
  gtest_discover_tests(truth_expert_core_test DISCOVERY_TIMEOUT 60)

  # A test-only stage that cuts clusters from the simulator's per-point ids, so the expert can run
  # behind a real source; built next to the test, never installed.
  set(_truth_fixture_dir "${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
  pnlidar_add_plugin(experts_truth_fixture SOURCES tests/fixture_stages.cpp
                     OUTPUT_DIRECTORY "${_truth_fixture_dir}" NO_INSTALL)
  pnlidar_add_plugin_test(truth_expert_stage_test PLUGIN experts_truth SOURCES tests/truth_stage_test.cpp
                          USES io_simulator)
  add_dependencies(truth_expert_stage_test pnlidar_experts_truth_fixture)
  target_compile_definitions(truth_expert_stage_test PRIVATE
    PNLIDAR_TRUTH_FIXTURE_DIR="${_truth_fixture_dir}"
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
