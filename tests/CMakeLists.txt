add_subdirectory(fixtures)

add_executable(framework_test
  framework/loader_test.cpp
  framework/pipeline_validation_test.cpp
  framework/executor_test.cpp
  framework/harness_test.cpp
  framework/params_test.cpp
  framework/cli_test.cpp
  framework/feature_set_test.cpp
  framework/sequence_range_test.cpp
  pipelines_validate_test.cpp)
target_include_directories(framework_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(framework_test PRIVATE pnlidar::framework GTest::gtest_main)
target_compile_definitions(framework_test PRIVATE
  PNLIDAR_FIXTURE_DIR="${PNLIDAR_FIXTURE_DIR}"
  PNLIDAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PNLIDAR_CLI="$<TARGET_FILE:pnlidar>")
get_property(_fixtures GLOBAL PROPERTY PNLIDAR_FIXTURE_TARGETS)
add_dependencies(framework_test pnlidar ${_fixtures})
gtest_discover_tests(framework_test DISCOVERY_TIMEOUT 60)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/sdk/CMakeLists.txt")
  add_subdirectory(sdk)
endif()

# A GoogleTest executable that drives the built `pnlidar` CLI (PNLIDAR_CLI) over the source tree.
function(pnlidar_cli_gtest name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE pnlidar::framework nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PNLIDAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PNLIDAR_CLI="$<TARGET_FILE:pnlidar>" PNLIDAR_FIXTURE_DIR="")
  add_dependencies(${name} pnlidar)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The CLI's data commands with the built-in plugins.
pnlidar_cli_gtest(cli_convert_test cli/convert_test.cpp)
# Offline training from labelled data: samples pipelines, `pnlidar train`, the model in a run.
pnlidar_cli_gtest(cli_train_test cli/train_test.cpp)
# Real KITTI frames: the refinement turns no correctly segmented person wrong (issue 12).
pnlidar_cli_gtest(cli_kitti_refine_test cli/kitti_refine_test.cpp)

# `run --resume` after a kill -9: samples, rounds and the model carried over.
add_test(NAME cli.resume
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/resume_test.sh" "$<TARGET_FILE:pnlidar>" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/resume")
set_tests_properties(cli.resume PROPERTIES TIMEOUT 60)
# eval.learning's rounds across `run --resume`: every round of the whole run reported.
add_test(NAME cli.learning_resume
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/learning_resume_test.sh" "$<TARGET_FILE:pnlidar>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/learning_resume")
set_tests_properties(cli.learning_resume PROPERTIES TIMEOUT 120)

# A full disk, a read-only output folder: located errors, no crash, and a run that resumes.
add_test(NAME cli.disk_faults
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/disk_faults_test.sh" "$<TARGET_FILE:pnlidar>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/disk_faults")
set_tests_properties(cli.disk_faults PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)

# The layer rule (docs/architecture.md): no plugin folder includes from or links to another.
# The self-test shows the check catches a breach of each kind.
add_test(NAME architecture.plugin_boundaries
         COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/architecture/plugin_boundaries.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME architecture.plugin_boundaries_self_test
         COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/architecture/plugin_boundaries.py" --self-test)
# Every plugin folder can be left out alone: the tree configures and generates without it.
add_test(NAME architecture.disable_each_plugin
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/disable_each_plugin" "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/architecture/disable_each_plugin.cmake")
set_tests_properties(architecture.disable_each_plugin PROPERTIES TIMEOUT 900 LABELS architecture)

# The segmentation report tool on real (short) runs.
add_test(NAME tools.segmentation_report
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tools/segmentation_report_test.sh" "$<TARGET_FILE:pnlidar>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/segmentation_report")
set_tests_properties(tools.segmentation_report PROPERTIES TIMEOUT 120)
add_test(NAME tools.classification_report
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tools/classification_report_test.sh" "$<TARGET_FILE:pnlidar>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/classification_report")
set_tests_properties(tools.classification_report PROPERTIES TIMEOUT 120)
add_test(NAME tools.learning_report
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tools/learning_report_test.sh" "$<TARGET_FILE:pnlidar>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/learning_report")
set_tests_properties(tools.learning_report PROPERTIES TIMEOUT 120)

# Sweeps: the file, its cells and records (unit), then `pnlidar sweep` and `report` for real,
# locally and on a one-node Slurm started by the test (skipped where it cannot start).
add_executable(sweep_file_test sweep/sweep_file_test.cpp)
target_link_libraries(sweep_file_test PRIVATE pnlidar_sweep GTest::gtest_main)
gtest_discover_tests(sweep_file_test DISCOVERY_TIMEOUT 60)
add_test(NAME cli.sweep
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_cli_test.sh" "$<TARGET_FILE:pnlidar>" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/sweep_cli")
set_tests_properties(cli.sweep PROPERTIES TIMEOUT 180)
add_test(NAME cli.sweep_slurm
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm_test.sh" "$<TARGET_FILE:pnlidar>" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm")
set_tests_properties(cli.sweep_slurm PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME cli.shipped_sweeps
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/sweep/shipped_sweeps_test.sh" "$<TARGET_FILE:pnlidar>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.shipped_sweeps PROPERTIES TIMEOUT 60)
# `pnlidar view`: a finished run's saved bird's-eye frames drawn again.
add_test(NAME cli.view
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/view_test.sh" "$<TARGET_FILE:pnlidar>" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/view")
set_tests_properties(cli.view PROPERTIES TIMEOUT 120)

pnlidar_scale_test_timeouts()
