# clustering.depth: Bogoslavskyi & Stachniss range-image clustering.
#
# core/ is plain C++ (no framework), on the range image of libs/range_image. The stage's
# framework-side helpers shared with clustering.run are in ../common/adapter.
add_library(pnlidar_depth_core STATIC core/depth_clusterer.cpp)
target_include_directories(pnlidar_depth_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_depth_core PUBLIC pnlidar::range_image)
pnlidar_core_library(pnlidar_depth_core)
target_compile_options(pnlidar_depth_core PRIVATE -fno-math-errno -fno-trapping-math)

pnlidar_add_plugin(clustering_depth SOURCES depth_stage.cpp LIBRARIES pnlidar_depth_core
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../common/adapter")

if(PNLIDAR_BUILD_TESTS)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  # The core alone, on hand-made points and simulated scans.
  add_executable(depth_core_test tests/depth_clusterer_test.cpp)
  target_link_libraries(depth_core_test PRIVATE pnlidar_depth_core pnlidar_range_image_testing GTest::gtest_main)
  target_compile_definitions(depth_core_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  gtest_discover_tests(depth_core_test DISCOVERY_TIMEOUT 60)

  # The stage through the harness, loading the built plugin; real VLP-16 data if present.
  # The real-data test reads its PCD with sources.pcd.
  pnlidar_add_plugin_test(depth_stage_test PLUGIN clustering_depth SOURCES tests/depth_stage_test.cpp USES io_pcd)
  target_compile_definitions(depth_stage_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
endif()
