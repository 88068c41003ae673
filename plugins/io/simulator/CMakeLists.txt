# sources.simulator: the built-in ray-cast LiDAR simulator (libs/sim) as a pipeline source.

pnlidar_add_plugin(io_simulator SOURCES simulator_stage.cpp LIBRARIES pnlidar::simulator_core)

if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(simulator_stage_test PLUGIN io_simulator SOURCES tests/simulator_stage_test.cpp)
  target_compile_definitions(simulator_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()
