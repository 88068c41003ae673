# classifiers.svm: LIBSVM training, dense RBF prediction.
pnlidar_require_libsvm()
add_library(pnlidar_svm_core STATIC core/libsvm_training.cpp core/dense_rbf_svm.cpp)
add_library(pnlidar::svm_core ALIAS pnlidar_svm_core)
target_include_directories(pnlidar_svm_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_svm_core PUBLIC pnlidar::classifier_core pnlidar::libsvm Eigen3::Eigen Threads::Threads)
pnlidar_core_library(pnlidar_svm_core)

pnlidar_add_plugin(classifiers_svm SOURCES svm_stage.cpp LIBRARIES pnlidar_svm_core pnlidar::classifier_common)

if(PNLIDAR_BUILD_TESTS)
  add_executable(svm_core_test tests/svm_core_test.cpp tests/dense_rbf_svm_test.cpp)
  target_link_libraries(svm_core_test PRIVATE pnlidar_svm_core pnlidar::classifier_testing GTest::gtest_main)
  gtest_discover_tests(svm_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(svm_stage_test PLUGIN classifiers_svm SOURCES tests/svm_stage_test.cpp
                          LIBRARIES pnlidar::classifier_core pnlidar::classifier_testing)
  target_compile_definitions(svm_stage_test PRIVATE
    PNLIDAR_CLASSIFIER_FIXTURE_DIR="${PNLIDAR_CLASSIFIER_FIXTURE_DIR}"
    PNLIDAR_CLASSIFIER_PLUGIN="$<TARGET_FILE:pnlidar_classifiers_svm>")
  add_dependencies(svm_stage_test pnlidar_fixture_classifiers)
endif()
