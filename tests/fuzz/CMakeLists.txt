# Fuzz targets: one per decoder or parser, each a LLVMFuzzerTestOneInput in targets/, with a
# seed corpus (corpus/<target>/, made by tests/fuzz/make_corpus.sh from our own outputs), a
# dictionary where the format has keywords (dict/<target>.dict) and the inputs that once
# crashed it (regressions/<target>/, replayed forever).
#
# In the default build each links a plain driver, and ctest runs it for a few seconds over
# its corpus (label fuzz_smoke). With -DPNLIDAR_FUZZ=ON (clang, tools/fuzz.sh) each links
# libFuzzer; the smoke tests stay, and fuzz_long.<target> runs 10^7 inputs (label fuzz_long,
# not part of a plain `ctest` run: `ctest -L fuzz_long`).

set(PNLIDAR_FUZZ_SMOKE_SECONDS 3 CACHE STRING "Seconds each fuzz target runs in the default test suite")
set(PNLIDAR_FUZZ_LONG_RUNS 10000000 CACHE STRING "Inputs each fuzz_long test runs")

if(NOT PNLIDAR_FUZZ)
  add_library(pnlidar_fuzz_driver STATIC standalone_main.cpp mutator.cpp)
  target_compile_features(pnlidar_fuzz_driver PUBLIC cxx_std_20)
endif()

# pnlidar_fuzz_target(<name> LIBRARIES ... [SOURCES ...] [DEPENDS ...])
function(pnlidar_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBRARIES;SOURCES;DEPENDS")
  set(target fuzz_${name})
  add_executable(${target} targets/${name}.cpp ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
  if(ARG_DEPENDS)
    add_dependencies(${target} ${ARG_DEPENDS})
  endif()

  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  set(regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
  set(dict "${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict")
  set(inputs "${corpus}")
  if(EXISTS "${regressions}")
    list(APPEND inputs "${regressions}")
  endif()
  # New inputs libFuzzer finds go to a folder in the build tree, never into the sources.
  set(found "${CMAKE_CURRENT_BINARY_DIR}/found/${name}")
  file(MAKE_DIRECTORY "${found}")
  if(PNLIDAR_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(dict_arg)
    if(EXISTS "${dict}")
      set(dict_arg "-dict=${dict}")
    endif()
    add_test(NAME fuzz.${name}
             COMMAND ${target} -max_total_time=${PNLIDAR_FUZZ_SMOKE_SECONDS} ${dict_arg} "-artifact_prefix=${found}/"
                     "${found}" ${inputs})
    add_test(NAME fuzz_long.${name}
             COMMAND ${target} -runs=${PNLIDAR_FUZZ_LONG_RUNS} ${dict_arg} "-artifact_prefix=${found}/"
                     -print_final_stats=1 "${found}" ${inputs})
    set_tests_properties(fuzz_long.${name} PROPERTIES LABELS fuzz_long TIMEOUT 86400)
  else()
    target_link_libraries(${target} PRIVATE pnlidar_fuzz_driver)
    set(dict_arg)
    if(EXISTS "${dict}")
      set(dict_arg --dict "${dict}")
    endif()
    add_test(NAME fuzz.${name}
             COMMAND ${target} --seconds ${PNLIDAR_FUZZ_SMOKE_SECONDS} ${dict_arg} --artifacts "${found}" ${inputs})
  endif()
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz_smoke TIMEOUT 120)
endfunction()

pnlidar_fuzz_target(pcd LIBRARIES pnlidar_pcd_core)
pnlidar_fuzz_target(kitti_velodyne LIBRARIES pnlidar_kitti_core)
pnlidar_fuzz_target(kitti_label LIBRARIES pnlidar_kitti_core)
pnlidar_fuzz_target(kitti_calib LIBRARIES pnlidar_kitti_core)
pnlidar_fuzz_target(velodyne_packets LIBRARIES pnlidar_velodyne_core)
pnlidar_fuzz_target(ros_messages LIBRARIES pnlidar_velodyne_core)

if(TARGET pnlidar_pcap_core)
  pnlidar_fuzz_target(pcap LIBRARIES pnlidar_pcap_core)
endif()
if(TARGET pnlidar_rosbag_core)
  pnlidar_fuzz_target(rosbag LIBRARIES pnlidar_rosbag_core)
endif()

get_property(_plugins GLOBAL PROPERTY PNLIDAR_BUILTIN_PLUGIN_TARGETS)
pnlidar_fuzz_target(pipeline_yaml LIBRARIES pnlidar::framework DEPENDS ${_plugins})
pnlidar_fuzz_target(sweep LIBRARIES pnlidar_sweep)
if(TARGET pnlidar_simulator_core)
  pnlidar_fuzz_target(scenario_yaml LIBRARIES pnlidar::simulator_core)
endif()
if(TARGET pnlidar_svm_core AND TARGET pnlidar_random_trees_core)
  pnlidar_fuzz_target(model_json LIBRARIES pnlidar_svm_core pnlidar_random_trees_core)
endif()
if(TARGET pnlidar_sample_files)
  pnlidar_fuzz_target(samples LIBRARIES pnlidar::sample_files)
  pnlidar_fuzz_target(samples_sidecar LIBRARIES pnlidar::sample_files)
endif()

# Every target, for `cmake --build <dir> --target fuzz_all` (tools/fuzz.sh).
get_property(_fuzz_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER _fuzz_targets INCLUDE REGEX "^fuzz_")
add_custom_target(fuzz_all DEPENDS ${_fuzz_targets})
