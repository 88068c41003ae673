# LIBSVM-format sample files with a JSON sidecar and an origins file: the one implementation,
# which learning.batch, sinks.samples and the classifiers (training_samples) use.
add_library(pnlidar_sample_files STATIC src/sample_files.cpp src/origins.cpp)
add_library(pnlidar::sample_files ALIAS pnlidar_sample_files)
target_include_directories(pnlidar_sample_files PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(pnlidar_sample_files PRIVATE nlohmann_json::nlohmann_json)
pnlidar_core_library(pnlidar_sample_files)

if(PNLIDAR_BUILD_TESTS)
  add_executable(sample_files_test tests/sample_files_test.cpp tests/recorded_samples_test.cpp)
  target_link_libraries(sample_files_test PRIVATE pnlidar::sample_files GTest::gtest_main)
  gtest_discover_tests(sample_files_test DISCOVERY_TIMEOUT 60)
endif()
