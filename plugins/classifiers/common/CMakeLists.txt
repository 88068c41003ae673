# What the classifier plugins share. Not a plugin: libraries the plugins link.
#   pnlidar::classifier_core     scaling, balancing, the model file;
#                                plain C++ with nlohmann-json, no framework header
#   pnlidar::classifier_common   the stage both families are built on (ports, resources,
#                                training rounds, model files) and their model base class
#   pnlidar::classifier_testing  synthetic labelled samples for tests and benchmarks
# Samples files (`training_samples`) are pnlidar::sample_files (libs/sample_files).


add_library(pnlidar_classifier_core STATIC
  core/feature_scaling.cpp
  core/balance.cpp
  core/model_file.cpp
  core/gate.cpp
  core/average_precision.cpp)
add_library(pnlidar::classifier_core ALIAS pnlidar_classifier_core)
target_include_directories(pnlidar_classifier_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(pnlidar_classifier_core PUBLIC nlohmann_json::nlohmann_json)
pnlidar_core_library(pnlidar_classifier_core)

add_library(pnlidar_classifier_common STATIC
  adapter/scaled_model.cpp
  adapter/training.cpp
  adapter/saved_models.cpp
  adapter/classifier_stage.cpp)
add_library(pnlidar::classifier_common ALIAS pnlidar_classifier_common)
target_link_libraries(pnlidar_classifier_common PUBLIC pnlidar_classifier_core pnlidar::framework
                      PRIVATE pnlidar::sample_files)
pnlidar_core_library(pnlidar_classifier_common)

add_library(pnlidar_classifier_testing INTERFACE)
add_library(pnlidar::classifier_testing ALIAS pnlidar_classifier_testing)
target_include_directories(pnlidar_classifier_testing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/testing")
target_link_libraries(pnlidar_classifier_testing INTERFACE pnlidar::sample_files)  # samples_file.h

if(PNLIDAR_BUILD_TESTS)
  add_executable(classifier_core_test tests/core_test.cpp tests/model_file_test.cpp tests/gate_test.cpp)
  target_link_libraries(classifier_core_test PRIVATE pnlidar_classifier_core pnlidar_classifier_testing GTest::gtest_main)
  gtest_discover_tests(classifier_core_test DISCOVERY_TIMEOUT 60)

  # A test-only plugin: a source of labelled feature rows that also publishes TrainingSets,
  # and a trivial classifier family on the shared stage. Stage tests of every family load it.
  pnlidar_add_plugin(fixture_classifiers
    SOURCES tests/fixture/feature_feeder.cpp tests/fixture/centroid_classifier.cpp tests/fixture/register.cpp
    LIBRARIES pnlidar_classifier_common
    NO_INSTALL OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fixture")
  set(PNLIDAR_CLASSIFIER_FIXTURE_DIR "${CMAKE_CURRENT_BINARY_DIR}/fixture" CACHE INTERNAL
      "folder of the classifier fixture plugin")

  add_executable(classifier_stage_test tests/classifier_stage_test.cpp tests/classifier_gate_test.cpp)
  target_link_libraries(classifier_stage_test PRIVATE pnlidar::framework pnlidar_classifier_core pnlidar_classifier_testing GTest::gtest_main)
  target_compile_definitions(classifier_stage_test PRIVATE
    PNLIDAR_CLASSIFIER_FIXTURE_DIR="${PNLIDAR_CLASSIFIER_FIXTURE_DIR}")
  add_dependencies(classifier_stage_test pnlidar_fixture_classifiers)
  gtest_discover_tests(classifier_stage_test DISCOVERY_TIMEOUT 60)
endif()
