# clustering.run: Zermas et al. Scan Line Run clustering, on the range image of
# libs/range_image.

add_library(pnlidar_run_core STATIC core/scan_line_run.cpp)
target_include_directories(pnlidar_run_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_run_core PUBLIC pnlidar::range_image)
pnlidar_core_library(pnlidar_run_core)

pnlidar_add_plugin(clustering_run SOURCES run_stage.cpp LIBRARIES pnlidar_run_core
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../common/adapter")

if(PNLIDAR_BUILD_TESTS)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  add_executable(run_core_test tests/scan_line_run_test.cpp)
  target_link_libraries(run_core_test PRIVATE pnlidar_run_core pnlidar_range_image_testing GTest::gtest_main)
  target_compile_definitions(run_core_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  gtest_discover_tests(run_core_test DISCOVERY_TIMEOUT 60)

  # The real-data test reads its PCD with sources.pcd.
  pnlidar_add_plugin_test(run_stage_test PLUGIN clustering_run SOURCES tests/run_stage_test.cpp USES io_pcd)
  target_compile_definitions(run_stage_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
endif()
