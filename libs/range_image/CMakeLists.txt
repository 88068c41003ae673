# The range image of a spinning LiDAR scan (rows = rings, columns = azimuth bins) and the
# assembly of its labelled cells into clusters: what clustering.depth, clustering.run and
# filters.ground_angle build on. Plain C++20.
add_library(pnlidar_range_image STATIC src/range_image.cpp src/cluster_assembly.cpp)
add_library(pnlidar::range_image ALIAS pnlidar_range_image)
target_include_directories(pnlidar_range_image PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
pnlidar_core_library(pnlidar_range_image)
# No errno from sqrt and no FP traps: sqrt is one instruction and selects need no branch, so
# the projection loop vectorises.
target_compile_options(pnlidar_range_image PRIVATE -fno-math-errno -fno-trapping-math)

if(PNLIDAR_BUILD_TESTS)
  add_executable(range_image_test tests/range_image_test.cpp)
  target_link_libraries(range_image_test PRIVATE pnlidar::range_image GTest::gtest_main)
  gtest_discover_tests(range_image_test DISCOVERY_TIMEOUT 60)
endif()
