# clustering.refine: repairs the clusters of any clusterer (split, ground residue, join).
# Its core uses the clustering family's shared vocabulary (clustering/common).
if(NOT TARGET pnlidar::clustering_core)
  message(STATUS "pnlidar: clustering/refine skipped: it needs clustering/common, which is disabled")
  return()
endif()
add_library(pnlidar_refine_core STATIC core/bev_grid.cpp core/cluster_refiner.cpp core/split.cpp core/join.cpp)
target_include_directories(pnlidar_refine_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_refine_core PUBLIC pnlidar::clustering_core)
pnlidar_core_library(pnlidar_refine_core)

pnlidar_add_plugin(clustering_refine
  SOURCES refine_stage.cpp
  LIBRARIES pnlidar_refine_core
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../common/adapter")

if(PNLIDAR_BUILD_TESTS)
  add_executable(refine_core_test tests/cluster_refiner_test.cpp tests/bev_grid_test.cpp tests/refine_scenes.cpp)
  target_link_libraries(refine_core_test PRIVATE pnlidar_refine_core GTest::gtest_main)
  gtest_discover_tests(refine_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(refine_stage_test PLUGIN clustering_refine SOURCES tests/refine_stage_test.cpp LIBRARIES GTest::gmock)
endif()
