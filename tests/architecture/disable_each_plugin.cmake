# cmake -P script run by the architecture.disable_each_plugin test: the tree configures and
# generates with each plugin folder disabled alone (PNLIDAR_DISABLE_PLUGINS), tests and
# benchmarks included, so that no folder depends on another being built. A family's common/
# is a library of that family, not a plugin, and is not disabled.
#
# Inputs (-D): SOURCE_DIR, WORK_DIR, GENERATOR, [MAKE_PROGRAM], [CXX_COMPILER].
cmake_minimum_required(VERSION 3.25)
foreach(var SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "disable_each_plugin.cmake: -D${var}=... is required")
  endif()
endforeach()

file(GLOB lists RELATIVE "${SOURCE_DIR}/plugins" "${SOURCE_DIR}/plugins/*/*/CMakeLists.txt")
list(SORT lists)
set(common_args -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}" -DPNLIDAR_BUILD_TESTS=ON
    -DPNLIDAR_BUILD_BENCHMARKS=ON -Wno-dev)
if(MAKE_PROGRAM)
  list(APPEND common_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(CXX_COMPILER)
  list(APPEND common_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")

set(failed "")
set(count 0)
foreach(list IN LISTS lists)
  get_filename_component(folder "${list}" DIRECTORY)
  if(folder MATCHES "/common$")
    continue()
  endif()
  math(EXPR count "${count} + 1")
  execute_process(COMMAND "${CMAKE_COMMAND}" ${common_args} "-DPNLIDAR_DISABLE_PLUGINS=${folder}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REGEX MATCH "CMake Error[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*" first "${err}")
    list(APPEND failed "${folder}")
    message(STATUS "FAILED with ${folder} disabled:\n${first}")
  else()
    message(STATUS "ok: ${folder} disabled")
  endif()
endforeach()
if(failed)
  list(JOIN failed ", " names)
  message(FATAL_ERROR "the tree does not configure with these folders disabled: ${names}")
endif()
message(STATUS "the tree configures with each of ${count} plugin folders disabled alone")
