# An out-of-tree pnlidar plugin: its own project, built against an installed pnlidar.
#
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=/path/to/pnlidar/prefix
#   cmake --build build
#   PNLIDAR_PLUGIN_PATH=$PWD/build pnlidar run pipeline.yaml
#
# See README.md for the details.
cmake_minimum_required(VERSION 3.25)
project(example_counter VERSION 1.0.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Optional: gives CMAKE_INSTALL_LIBDIR, which pnlidar_add_plugin() uses for its default
# install folder <prefix>/<libdir>/pnlidar/plugins (plain lib/pnlidar/plugins without it).
include(GNUInstallDirs)

# Gives the target pnlidar::framework (headers, compile settings, C++20) and the function
# pnlidar_add_plugin(). CMAKE_PREFIX_PATH (or pnlidar_DIR) says where pnlidar is installed.
# The compiler must be the one pnlidar was built with: a plugin built differently is refused
# at load time with a message naming both builds. A plugin that needs a given API asks for
# a version, e.g. find_package(pnlidar 0.1 CONFIG REQUIRED), which accepts 0.1.x only: the
# loader only loads plugins built against the same major.minor version anyway. This
# example builds against whichever pnlidar it finds.
find_package(pnlidar CONFIG REQUIRED)
message(STATUS "pnlidar ${pnlidar_VERSION} from ${pnlidar_DIR}")

# One plugin, pnlidar_example_counter.so, holding two stage types (example.ticker and
# example.sum). The framework-free core (counter.cpp) and the thin adapter that turns it
# into stages (stages.cpp) are built together; a larger project would make the core a
# library of its own (STATIC, POSITION_INDEPENDENT_CODE ON, CXX_VISIBILITY_PRESET hidden)
# with its own unit tests, and pass it in LIBRARIES.
#
# The plugin is built into this build folder and installs to
# <CMAKE_INSTALL_PREFIX>/lib/pnlidar/plugins (INSTALL_DESTINATION <dir> changes that).
# Installing into pnlidar's own prefix makes it a built-in plugin, found with no settings.
pnlidar_add_plugin(example_counter
  SOURCES src/counter.cpp src/stages.cpp
  INCLUDES src)

# A smoke test for `ctest`: runs the example pipeline with this build's plugin.
enable_testing()
add_test(NAME example_counter.pipeline
  COMMAND pnlidar::cli run "${CMAKE_CURRENT_SOURCE_DIR}/pipeline.yaml"
          --output "${CMAKE_CURRENT_BINARY_DIR}/pipeline-output" --quiet)
set_tests_properties(example_counter.pipeline PROPERTIES
  ENVIRONMENT "PNLIDAR_PLUGIN_PATH=$<TARGET_FILE_DIR:pnlidar_example_counter>")
