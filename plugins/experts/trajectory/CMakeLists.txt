# experts.p, experts.n, experts.random, experts.still_places: samples from tracked trajectories and still places.
add_library(pnlidar_trajectory_expert_core STATIC core/trajectory_rules.cpp core/trajectory_expert.cpp
            core/still_places.cpp)
target_include_directories(pnlidar_trajectory_expert_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
pnlidar_core_library(pnlidar_trajectory_expert_core)

pnlidar_add_plugin(experts_trajectory
  SOURCES trajectory_plugin.cpp expert_stages.cpp random_stage.cpp places_stage.cpp stage_support.cpp
  LIBRARIES pnlidar_trajectory_expert_core)

if(PNLIDAR_BUILD_TESTS)
  add_executable(trajectory_expert_core_test tests/trajectory_rules_test.cpp tests/trajectory_expert_test.cpp
                 tests/random_pick_test.cpp tests/still_places_test.cpp)
  target_link_libraries(trajectory_expert_core_test PRIVATE pnlidar_trajectory_expert_core GTest::gtest_main)
  gtest_discover_tests(trajectory_expert_core_test DISCOVERY_TIMEOUT 60)

  pnlidar_add_plugin_test(trajectory_expert_stage_test PLUGIN experts_trajectory
                          SOURCES tests/expert_stage_test.cpp tests/random_stage_test.cpp
                                  tests/places_stage_test.cpp)
endif()
