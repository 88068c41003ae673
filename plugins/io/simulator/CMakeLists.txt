# sources.simulator: the built-in ray-cast LiDAR simulator as a pipeline source.
add_subdirectory(core)
# The core is linked into the plugin: keep its symbols private to it.
set_target_properties(pnlidar_simulator_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

pnlidar_add_plugin(io_simulator SOURCES simulator_stage.cpp LIBRARIES pnlidar::simulator_core)

if(PNLIDAR_BUILD_TESTS)
  pnlidar_add_plugin_test(simulator_stage_test PLUGIN io_simulator SOURCES tests/simulator_stage_test.cpp)
  target_compile_definitions(simulator_stage_test PRIVATE
    PNLIDAR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/pipelines/scenarios")
endif()

# Test helpers on simulated scans for other plugins' tests (ground-removal rates, ...).
add_library(pnlidar_simulator_testing INTERFACE)
add_library(pnlidar::simulator_testing ALIAS pnlidar_simulator_testing)
target_include_directories(pnlidar_simulator_testing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/testing")
target_link_libraries(pnlidar_simulator_testing INTERFACE pnlidar::simulator_core)
