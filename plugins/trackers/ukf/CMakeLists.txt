# trackers.ukf: multi-target UKF / Kalman tracker with global nearest neighbour association
# (paper Sec. 4.2). The core is plain C++ and Eigen, tested alone; the benchmarks in
# bench/trackers link it through pnlidar::ukf_tracker_core. The Hungarian and greedy solvers
# are pnlidar::assignment (libs/assignment), shared with eval.tracking.
add_library(pnlidar_ukf_tracker_core STATIC
  core/estimators.cpp
  core/multi_target_tracker.cpp
  core/person_evidence.cpp
  core/person_identity.cpp
  core/track_birth.cpp)
add_library(pnlidar::ukf_tracker_core ALIAS pnlidar_ukf_tracker_core)
target_include_directories(pnlidar_ukf_tracker_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core/include")
target_link_libraries(pnlidar_ukf_tracker_core PUBLIC pnlidar::assignment pnlidar::geometry Eigen3::Eigen)
pnlidar_core_library(pnlidar_ukf_tracker_core)

pnlidar_add_plugin(trackers_ukf SOURCES ukf_tracker_stage.cpp LIBRARIES pnlidar::ukf_tracker_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(ukf_tracker_core_test
    tests/filter_test.cpp
    tests/tracker_test.cpp
    tests/tracker_garbage_test.cpp
    tests/person_evidence_test.cpp
    tests/person_identity_test.cpp)
  target_link_libraries(ukf_tracker_core_test PRIVATE pnlidar::ukf_tracker_core GTest::gtest_main)
  # The tests also reach the core's private headers (core/...).
  target_include_directories(ukf_tracker_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  # The suites (Birth, Gating, Association, ...) are named for what they test; the prefix keeps
  # their ctest names apart from other plugins'.
  gtest_discover_tests(ukf_tracker_core_test TEST_PREFIX "ukf_tracker." DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(ukf_tracker_stage_test PLUGIN trackers_ukf SOURCES tests/ukf_tracker_stage_test.cpp)

  # The tracker between the simulator's segmentation and eval.tracking (the plugins it USES
  # are built before it when they are built at all; it skips when one is left out).
  pnlidar_add_plugin_test(ukf_tracking_pipeline_test PLUGIN trackers_ukf SOURCES tests/tracking_pipeline_test.cpp
    USES io_simulator filters_ground_z clustering_adaptive filters_human_size eval_tracking)
  target_compile_definitions(ukf_tracking_pipeline_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
