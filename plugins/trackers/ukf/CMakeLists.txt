# trackers.ukf: multi-target UKF / Kalman tracker with global nearest neighbour association
# (paper Sec. 4.2). The core is plain C++ and Eigen, tested alone; the benchmarks in
# bench/trackers link it through pnlidar::ukf_tracker_core. The Hungarian and greedy solvers
# are pnlidar::assignment (plugins/trackers/common), shared with eval.tracking.
add_library(pnlidar_ukf_tracker_core STATIC
  core/estimators.cpp
  core/multi_target_tracker.cpp
  core/person_evidence.cpp
  core/person_identity.cpp
  core/track_birth.cpp)
add_library(pnlidar::ukf_tracker_core ALIAS pnlidar_ukf_tracker_core)
target_include_directories(pnlidar_ukf_tracker_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_link_libraries(pnlidar_ukf_tracker_core PUBLIC pnlidar::assignment Eigen3::Eigen)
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
  # The suites (Birth, Gating, Association, ...) are named for what they test; the prefix keeps
  # their ctest names apart from other plugins'.
  gtest_discover_tests(ukf_tracker_core_test TEST_PREFIX "ukf_tracker." DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(ukf_tracker_stage_test PLUGIN trackers_ukf SOURCES tests/ukf_tracker_stage_test.cpp)

  # The tracker between the simulator's segmentation and eval.tracking (plugins configured
  # later: the dependencies are added once every target exists). Skips when one is left out.
  pnlidar_add_plugin_test(ukf_tracking_pipeline_test PLUGIN trackers_ukf SOURCES tests/tracking_pipeline_test.cpp)
  target_compile_definitions(ukf_tracking_pipeline_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
  cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL cmake_language EVAL CODE [[
    foreach(_plugin pnlidar_io_simulator pnlidar_filters_ground_z pnlidar_clustering_adaptive
                    pnlidar_filters_human_size pnlidar_eval_tracking)
      if(TARGET ${_plugin})
        add_dependencies(ukf_tracking_pipeline_test ${_plugin})
      endif()
    endforeach()
  ]])
endif()
