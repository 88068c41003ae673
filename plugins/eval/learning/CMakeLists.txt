# eval.learning: online learning analysed per round (paper Sec. 7.2-7.3: Table 5, Fig. 15).

# Framework-free core: true labels and their history, the stability analysis, the held-out set
# (scored with libs/scoring, pnlidar::classification_score), the per-round record and its JSON.
add_library(pnlidar_learning_eval_core STATIC
  core/stability.cpp core/cluster_truth.cpp core/round_tally.cpp core/held_out_set.cpp
  core/learning_report.cpp core/learning_state.cpp)
target_include_directories(pnlidar_learning_eval_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_link_libraries(pnlidar_learning_eval_core PUBLIC pnlidar::classification_score nlohmann_json::nlohmann_json)
pnlidar_core_library(pnlidar_learning_eval_core)

pnlidar_add_plugin(eval_learning SOURCES learning_stage.cpp learning_contract.cpp
                   LIBRARIES pnlidar_learning_eval_core pnlidar::classification_stage_support)

if(PNLIDAR_BUILD_TESTS)
  add_executable(learning_eval_core_test
    tests/stability_test.cpp tests/cluster_truth_test.cpp tests/held_out_set_test.cpp)
  target_link_libraries(learning_eval_core_test PRIVATE pnlidar_learning_eval_core GTest::gtest_main)
  gtest_discover_tests(learning_eval_core_test DISCOVERY_TIMEOUT 60)

  # A test-only stage that publishes whatever arrives on its inputs (a model made in the test, a
  # training set) on the model and training_set resources; built next to the test, never installed.
  set(_learning_fixture_dir "${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
  pnlidar_add_plugin(eval_learning_fixture SOURCES tests/fixture/resource_relay.cpp
                     OUTPUT_DIRECTORY "${_learning_fixture_dir}" NO_INSTALL)
  pnlidar_add_plugin_test(learning_eval_stage_test PLUGIN eval_learning
                          SOURCES tests/learning_rounds_test.cpp tests/learning_held_out_test.cpp)
  add_dependencies(learning_eval_stage_test pnlidar_eval_learning_fixture)
  # The report's JSON, tested directly.
  target_sources(learning_eval_stage_test PRIVATE tests/learning_summary_test.cpp)
  target_include_directories(learning_eval_stage_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(learning_eval_stage_test PRIVATE pnlidar_learning_eval_core)
  target_compile_definitions(learning_eval_stage_test PRIVATE PNLIDAR_LEARNING_FIXTURE_DIR="${_learning_fixture_dir}")
endif()
