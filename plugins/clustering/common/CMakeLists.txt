# The clustering cores shared by clustering.euclidean and clustering.adaptive. Not a plugin:
# two static libraries the plugins link.
#   pnlidar_clustering_core  rings, the exact voxel-grid / union-find engine, the fast
#                            clusterers; plain C++20, no dependency at all
#   pnlidar_clustering_pcl   the PCL reference implementations (PCL private to it)

add_library(pnlidar_clustering_core STATIC
  core/rings.cpp
  core/grid_components.cpp
  core/clusterers.cpp)
add_library(pnlidar::clustering_core ALIAS pnlidar_clustering_core)
target_include_directories(pnlidar_clustering_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# The distance rule must round exactly as FLANN's float code (no fused multiply-add), in the
# library and in every file that includes types.h.
target_compile_options(pnlidar_clustering_core PUBLIC -ffp-contract=off PRIVATE -Wall -Wextra)
pnlidar_core_library(pnlidar_clustering_core)

# PCL's config searches every optional dependency of its modules (VTK, Qt, OpenNI, ...);
# none is needed here (as in plugins/io/pcd). pcl_io is only for the tests and benchmarks
# that read PCD files.
foreach(_pcl_unused IN ITEMS VTK OpenNI OpenNI2 libusb)
  set(CMAKE_DISABLE_FIND_PACKAGE_${_pcl_unused} ON)
endforeach()
find_package(PCL 1.13 QUIET REQUIRED COMPONENTS common kdtree search segmentation io)

add_library(pnlidar_clustering_pcl STATIC core/pcl_clusterers.cpp)
add_library(pnlidar::clustering_pcl ALIAS pnlidar_clustering_pcl)
target_link_libraries(pnlidar_clustering_pcl
  PUBLIC pnlidar_clustering_core
  PRIVATE pcl_segmentation pcl_search pcl_kdtree pcl_common)
pnlidar_core_library(pnlidar_clustering_pcl)

set(_clustering_shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
cmake_path(NORMAL_PATH _clustering_shared_data)

if(PNLIDAR_BUILD_TESTS)
  # Simulated test scenes for the range-image clusterers (clustering.depth, clustering.run).
  add_library(pnlidar_range_image_testing INTERFACE)
  target_include_directories(pnlidar_range_image_testing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/testing")
  target_link_libraries(pnlidar_range_image_testing INTERFACE pnlidar::simulator_core)

  # The cores alone: ring radii, hand-made clouds, both implementations against a
  # brute-force pair check.
  add_executable(clustering_core_test tests/core_test.cpp tests/test_clouds.cpp)
  target_include_directories(clustering_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  target_link_libraries(clustering_core_test PRIVATE pnlidar_clustering_pcl GTest::gmock GTest::gtest_main)
  gtest_discover_tests(clustering_core_test DISCOVERY_TIMEOUT 60)

  # fast == pcl on simulated VLP-16 / HDL-64E scans and a real VLP-16 PCD ...
  add_executable(clustering_equivalence_test tests/equivalence_test.cpp tests/test_clouds.cpp)
  target_include_directories(clustering_equivalence_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  target_link_libraries(clustering_equivalence_test PRIVATE
    pnlidar_clustering_pcl pnlidar::simulator_core pcl_io pcl_common GTest::gtest_main)
  target_compile_definitions(clustering_equivalence_test PRIVATE
    PNLIDAR_SHARED_DATA_DIR="${_clustering_shared_data}"
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  gtest_discover_tests(clustering_equivalence_test DISCOVERY_TIMEOUT 60)

  # ... and on the real KITTI HDL-64E frames (its own binary: PCL takes seconds there).
  add_executable(clustering_kitti_equivalence_test tests/kitti_equivalence_test.cpp tests/test_clouds.cpp)
  target_include_directories(clustering_kitti_equivalence_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  target_link_libraries(clustering_kitti_equivalence_test PRIVATE pnlidar_clustering_pcl GTest::gtest_main)
  target_compile_definitions(clustering_kitti_equivalence_test PRIVATE
    PNLIDAR_SHARED_DATA_DIR="${_clustering_shared_data}")
  gtest_discover_tests(clustering_kitti_equivalence_test DISCOVERY_TIMEOUT 60)
endif()
