# SDK test: does an installed pnlidar work for a third party?
#
# third_party_plugin_test.cmake installs this build tree into a fresh prefix, builds
# examples/third_party_plugin against it out of tree (find_package(pnlidar) through
# CMAKE_PREFIX_PATH, with Ninja), and runs the example's pipeline with the installed
# `pnlidar`, first with the plugin on PNLIDAR_PLUGIN_PATH, then installed into the prefix
# among the built-in plugins. It uses no built-in plugin, only checks that whichever are
# installed load. Run it with `ctest -L sdk`; it needs the tree built first (like every test).
#
# The example is built with this build's compiler and CMAKE_CXX_FLAGS: the loader refuses
# plugins whose build fingerprint differs from the framework's, and what is checked here is
# the package, not that rule (the framework tests cover it).

if(CMAKE_GENERATOR MATCHES "Ninja")
  set(_sdk_generator "${CMAKE_GENERATOR}")
  set(_sdk_make_program "${CMAKE_MAKE_PROGRAM}")
else()
  find_program(PNLIDAR_NINJA_EXECUTABLE NAMES ninja ninja-build)
  if(PNLIDAR_NINJA_EXECUTABLE)
    set(_sdk_generator "Ninja")
    set(_sdk_make_program "${PNLIDAR_NINJA_EXECUTABLE}")
  else()
    set(_sdk_generator "${CMAKE_GENERATOR}")
    set(_sdk_make_program "${CMAKE_MAKE_PROGRAM}")
  endif()
endif()
if(_sdk_generator MATCHES "Multi-Config")
  set(_sdk_generator "Ninja")
endif()

add_test(NAME sdk.third_party_plugin
  COMMAND "${CMAKE_COMMAND}"
    "-DPNLIDAR_BUILD_DIR=${pnlidar_BINARY_DIR}"
    "-DPNLIDAR_CONFIG=$<CONFIG>"
    "-DPNLIDAR_BINDIR=${CMAKE_INSTALL_BINDIR}"
    "-DPNLIDAR_LIBDIR=${CMAKE_INSTALL_LIBDIR}"
    "-DPNLIDAR_DATADIR=${CMAKE_INSTALL_DATADIR}"
    "-DPNLIDAR_PLUGIN_SUBDIR=${PNLIDAR_PLUGIN_SUBDIR}"
    "-DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/third_party_plugin"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/third_party_plugin"
    "-DGENERATOR=${_sdk_generator}"
    "-DMAKE_PROGRAM=${_sdk_make_program}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/third_party_plugin_test.cmake")
set_tests_properties(sdk.third_party_plugin PROPERTIES LABELS sdk TIMEOUT 300)
unset(_sdk_generator)
unset(_sdk_make_program)

pnlidar_scale_test_timeouts()
