# Planar geometry that several families share: angles wrapped into one turn, and poses on the
# floor (x, y, heading) with their composition. Header only, plain C++20.
add_library(pnlidar_geometry INTERFACE)
add_library(pnlidar::geometry ALIAS pnlidar_geometry)
target_include_directories(pnlidar_geometry INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(pnlidar_geometry INTERFACE cxx_std_20)

if(PNLIDAR_BUILD_TESTS)
  add_executable(geometry_test tests/angles_test.cpp tests/pose2_test.cpp)
  target_link_libraries(geometry_test PRIVATE pnlidar::geometry GTest::gtest_main)
  gtest_discover_tests(geometry_test TEST_PREFIX "geometry." DISCOVERY_TIMEOUT 60)
endif()
