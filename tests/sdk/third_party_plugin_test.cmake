# cmake -P script run by the sdk.third_party_plugin test (see CMakeLists.txt here).
#
# Inputs (-D): PNLIDAR_BUILD_DIR, PNLIDAR_CONFIG, PNLIDAR_BINDIR, PNLIDAR_LIBDIR, PNLIDAR_DATADIR, PNLIDAR_PLUGIN_SUBDIR,
# EXAMPLE_SOURCE_DIR, WORK_DIR, GENERATOR, MAKE_PROGRAM, CXX_COMPILER,
# CXX_COMPILER_LAUNCHER, CXX_FLAGS.
#
# Everything it makes is under WORK_DIR, wiped at the start and left behind for a look
# after a failure:
#   WORK_DIR/prefix   the installed pnlidar (and, in the last step, the example plugin)
#   WORK_DIR/build    the example's build tree
#   WORK_DIR/out*     the runs' output folders
cmake_minimum_required(VERSION 3.25)

foreach(var PNLIDAR_BUILD_DIR PNLIDAR_BINDIR PNLIDAR_LIBDIR PNLIDAR_PLUGIN_SUBDIR EXAMPLE_SOURCE_DIR WORK_DIR
            GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "third_party_plugin_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT PNLIDAR_CONFIG)
  set(PNLIDAR_CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
set(pnlidar "${prefix}/${PNLIDAR_BINDIR}/pnlidar")
set(plugin_dir "${prefix}/${PNLIDAR_LIBDIR}/${PNLIDAR_PLUGIN_SUBDIR}")
set(pipeline "${EXAMPLE_SOURCE_DIR}/pipeline.yaml")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# What the installed tree finds must come from the installed tree alone.
unset(ENV{PNLIDAR_PLUGIN_PATH})
unset(ENV{LD_LIBRARY_PATH})

# run(<step> <out-var> <command>...): runs the command, fails the test unless it exits 0,
# and stores its standard output in <out-var>.
function(run step out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${WORK_DIR}")
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "FAILED: ${step} (exit ${rc})\n  command: ${cmd}\n"
                        "--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  message(STATUS "ok: ${step}")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(fail step message)
  message(FATAL_ERROR "FAILED: ${step}: ${message}")
endfunction()

# expect_contains(<step> <text> <needle>...)
function(expect_contains step text)
  foreach(needle IN LISTS ARGN)
    string(FIND "${text}" "${needle}" at)
    if(at EQUAL -1)
      fail("${step}" "'${needle}' not found in:\n${text}")
    endif()
  endforeach()
endfunction()

# expect_under(<step> <path> <dir>): <path>, with symlinks and '..' resolved, is in <dir>.
function(expect_under step path dir)
  file(REAL_PATH "${path}" real)
  file(REAL_PATH "${dir}" real_dir)
  cmake_path(IS_PREFIX real_dir "${real}" NORMALIZE inside)
  if(NOT inside)
    fail("${step}" "${path} is not in ${dir}")
  endif()
endfunction()

# expect_runpath(<step> <elf file> <expected>): the file's RUNPATH is exactly <expected>.
function(expect_runpath step file expected)
  file(READ_ELF "${file}" RUNPATH runpath RPATH rpath CAPTURE_ERROR err)
  if(err)
    fail("${step}" "cannot read ${file}: ${err}")
  endif()
  if(NOT "${runpath}${rpath}" STREQUAL "${expected}")
    fail("${step}" "${file} has RUNPATH '${runpath}' RPATH '${rpath}', expected RUNPATH '${expected}'")
  endif()
  message(STATUS "ok: ${step}")
endfunction()

# expect_sum(<step> <output dir>): the example pipeline's metrics are right.
function(expect_sum step out_dir)
  if(NOT EXISTS "${out_dir}/metrics.json")
    fail("${step}" "${out_dir}/metrics.json was not written")
  endif()
  file(READ "${out_dir}/metrics.json" json)
  foreach(field kind frames sum)
    string(JSON ${field} ERROR_VARIABLE err GET "${json}" sum ${field})
    if(err)
      fail("${step}" "metrics.json has no sum.${field} (${err}):\n${json}")
    endif()
  endforeach()
  # pipeline.yaml: count 100, start 1, step 1 -> 1 + 2 + ... + 100.
  if(NOT kind STREQUAL "example_sum" OR NOT frames EQUAL 100 OR NOT sum EQUAL 5050)
    fail("${step}" "expected kind example_sum, frames 100, sum 5050 in metrics.json:\n${json}")
  endif()
  message(STATUS "ok: ${step}")
endfunction()

# 1. Install the build tree, as `cmake --install` would for a user.
run("install pnlidar" out
    "${CMAKE_COMMAND}" --install "${PNLIDAR_BUILD_DIR}" --prefix "${prefix}" --config "${PNLIDAR_CONFIG}")
foreach(f ${PNLIDAR_BINDIR}/pnlidar ${PNLIDAR_LIBDIR}/libpnlidar.so include/pnlidar/plugin.h include/pnlidar/version.h
          ${PNLIDAR_LIBDIR}/cmake/pnlidar/pnlidarConfig.cmake
          ${PNLIDAR_LIBDIR}/cmake/pnlidar/pnlidarConfigVersion.cmake
          ${PNLIDAR_LIBDIR}/cmake/pnlidar/PnlidarPlugin.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    fail("install pnlidar" "${prefix}/${f} was not installed")
  endif()
endforeach()
if(NOT IS_DIRECTORY "${plugin_dir}")
  fail("install pnlidar" "the built-in plugin folder ${plugin_dir} was not installed")
endif()
# Relative, so that the tree works wherever it is installed or moved.
file(RELATIVE_PATH bin_to_lib "${prefix}/${PNLIDAR_BINDIR}" "${prefix}/${PNLIDAR_LIBDIR}")
expect_runpath("bin/pnlidar finds the installed library" "${pnlidar}" "$ORIGIN/${bin_to_lib}")

# 2. The installed CLI loads the installed built-in plugins, whichever there are, with no
#    environment variable.
run("pnlidar plugins (installed built-ins only)" out "${pnlidar}" plugins --json)
string(JSON n_loaded LENGTH "${out}" plugins)
file(GLOB builtins "${plugin_dir}/pnlidar_*.so")
list(LENGTH builtins n_installed)
if(NOT n_loaded EQUAL n_installed)
  fail("pnlidar plugins (installed built-ins only)"
       "${n_installed} plugins installed in ${plugin_dir} but ${n_loaded} loaded:\n${out}")
endif()
if(n_loaded GREATER 0)
  math(EXPR last "${n_loaded} - 1")
  foreach(i RANGE ${last})
    string(JSON path GET "${out}" plugins ${i} path)
    expect_under("built-in plugin ${path} comes from the prefix" "${path}" "${plugin_dir}")
  endforeach()
endif()

# 2b. A pipeline outside the repository names a shipped scenario by name, and the installed
#     tree's copy is the one used (run.json records the resolved path).
if(EXISTS "${plugin_dir}/pnlidar_io_simulator.so" AND PNLIDAR_DATADIR)
  file(WRITE "${WORK_DIR}/by_name.yaml"
       "schema: pnlidar.pipeline/v1\nstages:\n  - {name: source, type: sources.simulator, params: {scenario: tiny, frames: 2}}\n")
  run("pnlidar run (a shipped scenario by name)" out
      "${pnlidar}" run "${WORK_DIR}/by_name.yaml" --output "${WORK_DIR}/out-by-name" --quiet)
  file(READ "${WORK_DIR}/out-by-name/run.json" run_json)
  string(JSON scenario GET "${run_json}" stages 0 params scenario)
  expect_under("the scenario named 'tiny' is the installed one" "${scenario}"
               "${prefix}/${PNLIDAR_DATADIR}/pnlidar/pipelines/scenarios")
endif()

# 3. Build the example out of tree against the installed package, as its README says.
set(configure_args -S "${EXAMPLE_SOURCE_DIR}" -B "${build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DCMAKE_BUILD_TYPE=${PNLIDAR_CONFIG}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
    # The same libdir as pnlidar's (lib/<multiarch> under /usr), for the last step.
    "-DCMAKE_INSTALL_LIBDIR=${PNLIDAR_LIBDIR}"
    # Never a pnlidar registered by an earlier build in ~/.cmake/packages.
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(CXX_COMPILER_LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER}")
endif()
run("configure the example" out "${CMAKE_COMMAND}" ${configure_args})
file(STRINGS "${build}/CMakeCache.txt" found_dir REGEX "^pnlidar_DIR:")
string(REGEX REPLACE "^pnlidar_DIR:[A-Z]+=" "" found_dir "${found_dir}")
expect_under("find_package(pnlidar) found the installed package" "${found_dir}" "${prefix}")
run("build the example" out "${CMAKE_COMMAND}" --build "${build}" --parallel 2)
set(plugin "${build}/pnlidar_example_counter.so")
if(NOT EXISTS "${plugin}")
  fail("build the example" "${plugin} was not built (by default, plugins go to the consumer's build folder)")
endif()

# 4. The installed CLI, with the example's build folder on PNLIDAR_PLUGIN_PATH.
set(ENV{PNLIDAR_PLUGIN_PATH} "${build}")
run("pnlidar plugins (PNLIDAR_PLUGIN_PATH)" out "${pnlidar}" plugins)
expect_contains("pnlidar plugins lists the example" "${out}" example.ticker example.sum
                pnlidar_example_counter.so)
run("pnlidar describe example.ticker" out "${pnlidar}" describe example.ticker)
expect_contains("pnlidar describe example.ticker" "${out}" "example.ticker (source)" example.Count count)
run("pnlidar describe example.sum" out "${pnlidar}" describe example.sum)
expect_contains("pnlidar describe example.sum" "${out}" "example.sum (evaluator)")
run("pnlidar run (PNLIDAR_PLUGIN_PATH)" out
    "${pnlidar}" run "${pipeline}" --output "${WORK_DIR}/out" --quiet)
expect_sum("metrics of the run with PNLIDAR_PLUGIN_PATH" "${WORK_DIR}/out")

# 5. The example installed into pnlidar's prefix is a built-in plugin: found with no
#    environment variable, relative to the installed libpnlidar.so.
unset(ENV{PNLIDAR_PLUGIN_PATH})
run("install the example into the pnlidar prefix" out
    "${CMAKE_COMMAND}" --install "${build}" --prefix "${prefix}" --config "${PNLIDAR_CONFIG}")
set(installed_plugin "${plugin_dir}/pnlidar_example_counter.so")
if(NOT EXISTS "${installed_plugin}")
  fail("install the example into the pnlidar prefix"
       "${installed_plugin} was not installed (default destination: lib/pnlidar/plugins)")
endif()
expect_runpath("the installed example plugin finds libpnlidar.so" "${installed_plugin}"
               "${prefix}/${PNLIDAR_LIBDIR}")
run("pnlidar describe example.ticker (installed)" out "${pnlidar}" describe example.ticker --json)
string(JSON library GET "${out}" library)
expect_under("example.ticker comes from the built-in folder" "${library}" "${plugin_dir}")
run("pnlidar run (installed plugin)" out
    "${pnlidar}" run "${pipeline}" --output "${WORK_DIR}/out-installed" --quiet)
expect_sum("metrics of the run with the installed plugin" "${WORK_DIR}/out-installed")

message(STATUS "sdk.third_party_plugin: all checks passed")
