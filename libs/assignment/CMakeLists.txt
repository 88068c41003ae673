# The assignment solvers shared by trackers.ukf (track-observation association) and
# eval.tracking (CLEAR MOT matching): one static library, plain C++20.
add_library(pnlidar_assignment STATIC src/assignment.cpp)
add_library(pnlidar::assignment ALIAS pnlidar_assignment)
target_include_directories(pnlidar_assignment PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
pnlidar_core_library(pnlidar_assignment)

if(PNLIDAR_BUILD_TESTS)
  # Hungarian and greedy against exhaustive search and the greedy rule spelled out.
  add_executable(assignment_test tests/assignment_test.cpp)
  target_link_libraries(assignment_test PRIVATE pnlidar::assignment GTest::gtest_main)
  # The suites (Hungarian, Greedy) are named for the solver; the prefix keeps their ctest
  # names apart from other folders'.
  gtest_discover_tests(assignment_test TEST_PREFIX "assignment." DISCOVERY_TIMEOUT 60)
endif()
