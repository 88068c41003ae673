# clustering.depth: Bogoslavskyi & Stachniss range-image clustering.
#
# core/ is plain C++ (no framework). Its range image and cluster assembly are a library of
# their own, pnlidar::range_image, which clustering.run and filters.ground_angle build on too:
# disabling this folder (PNLIDAR_DISABLE_PLUGINS) disables those two as well.
add_library(pnlidar_range_image STATIC core/range_image.cpp core/cluster_assembly.cpp)
add_library(pnlidar::range_image ALIAS pnlidar_range_image)
target_include_directories(pnlidar_range_image PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_compile_features(pnlidar_range_image PUBLIC cxx_std_20)
# Framework-side helpers for the stages built on the range image (clustering.depth, .run).
add_library(pnlidar_range_image_stage INTERFACE)
add_library(pnlidar::range_image_stage ALIAS pnlidar_range_image_stage)
target_include_directories(pnlidar_range_image_stage INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/adapter")
target_link_libraries(pnlidar_range_image_stage INTERFACE pnlidar::range_image)

add_library(pnlidar_depth_core STATIC core/depth_clusterer.cpp)
target_link_libraries(pnlidar_depth_core PUBLIC pnlidar::range_image)

foreach(_core IN ITEMS pnlidar_range_image pnlidar_depth_core)
  pnlidar_core_library(${_core})
  # No errno from sqrt and no FP traps: sqrt is one instruction and selects need no branch,
  # so the projection loop vectorises.
  target_compile_options(${_core} PRIVATE -fno-math-errno -fno-trapping-math)
endforeach()

pnlidar_add_plugin(clustering_depth SOURCES depth_stage.cpp LIBRARIES pnlidar_depth_core pnlidar::range_image_stage)

if(PNLIDAR_BUILD_TESTS)
  set(_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
  cmake_path(NORMAL_PATH _shared_data)

  # Simulated test scenes, shared with clustering.run's tests.
  add_library(pnlidar_range_image_testing INTERFACE)
  target_include_directories(pnlidar_range_image_testing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  target_link_libraries(pnlidar_range_image_testing INTERFACE pnlidar::simulator_core)

  # The core alone, on hand-made points and simulated scans.
  add_executable(depth_core_test tests/range_image_test.cpp tests/depth_clusterer_test.cpp)
  target_link_libraries(depth_core_test PRIVATE pnlidar_depth_core pnlidar_range_image_testing GTest::gtest_main)
  target_compile_definitions(depth_core_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  gtest_discover_tests(depth_core_test DISCOVERY_TIMEOUT 60)

  # The stage through the harness, loading the built plugin; real VLP-16 data if present.
  # The real-data test reads its PCD with sources.pcd.
  pnlidar_add_plugin_test(depth_stage_test PLUGIN clustering_depth SOURCES tests/depth_stage_test.cpp USES io_pcd)
  target_compile_definitions(depth_stage_test PRIVATE PNLIDAR_SHARED_DATA_DIR="${_shared_data}")
endif()
