# classifiers.random_trees: OpenCV's random forest on the shared classifier stage.
pnlidar_require_opencv(core ml)
add_library(pnlidar_random_trees_core STATIC core/random_forest.cpp core/forest_checks.cpp core/forest_text.cpp)
add_library(pnlidar::random_trees_core ALIAS pnlidar_random_trees_core)
target_include_directories(pnlidar_random_trees_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_random_trees_core PUBLIC pnlidar::opencv_ml pnlidar::opencv_core)
pnlidar_core_library(pnlidar_random_trees_core)

pnlidar_add_plugin(classifiers_random_trees SOURCES random_trees_stage.cpp
                   LIBRARIES pnlidar_random_trees_core pnlidar::classifier_common)

if(PNLIDAR_BUILD_TESTS)
  add_executable(random_trees_core_test tests/random_forest_test.cpp)
  target_link_libraries(random_trees_core_test PRIVATE pnlidar_random_trees_core pnlidar::classifier_testing
                        GTest::gtest_main)
  # The tests also reach the core's private headers (core/...).
  target_include_directories(random_trees_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(random_trees_core_test PRIVATE
                             PNLIDAR_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
  gtest_discover_tests(random_trees_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(random_trees_stage_test PLUGIN classifiers_random_trees
                          SOURCES tests/random_trees_stage_test.cpp
                          LIBRARIES pnlidar::classifier_core pnlidar::classifier_testing)
  target_compile_definitions(random_trees_stage_test PRIVATE
    PNLIDAR_CLASSIFIER_FIXTURE_DIR="${PNLIDAR_CLASSIFIER_FIXTURE_DIR}"
    PNLIDAR_CLASSIFIER_PLUGIN="$<TARGET_FILE:pnlidar_classifiers_random_trees>")
  add_dependencies(random_trees_stage_test pnlidar_fixture_classifiers)
endif()
