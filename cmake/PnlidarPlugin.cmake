# pnlidar_add_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...] [INCLUDES <dir>...]
#                    [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>] [NO_INSTALL])
#
# Builds one pnlidar plugin: a MODULE library named pnlidar_<name>.so that exports only its
# manifest and its registration function. <name> is the name given to PNLIDAR_PLUGIN() in
# the sources (the function defines PNLIDAR_PLUGIN_NAME to it). The CMake target is
# pnlidar_<name>. The rules below are what keeps plugins safe to load side by side with
# RTLD_LOCAL:
#  - hidden visibility, so no plugin's symbols can interpose another's;
#  - -Wl,-z,defs, so a missing dependency fails at link time rather than at dlopen;
#  - the framework linked as a shared library, so there is one copy of its state;
#  - PNLIDAR_PLUGIN_MODULE defined, which makes PNLIDAR_PLUGIN() emit the exported aliases.
#
# This file is used in two places:
#  - in the pnlidar source tree, for the built-in plugins: they go to the build tree's
#    <libdir>/pnlidar/plugins and install to <prefix>/<libdir>/pnlidar/plugins, next to
#    the framework, where the framework finds them by itself;
#  - from an installed pnlidar, through find_package(pnlidar CONFIG), for third-party
#    plugins: they go to the consumer's build tree (CMAKE_LIBRARY_OUTPUT_DIRECTORY if set,
#    else the current binary directory) and install to <consumer prefix>/lib/pnlidar/plugins.
#    Installing into the same prefix as pnlidar puts them among the built-in plugins
#    (found with no configuration); anywhere else, name the folder in PNLIDAR_PLUGIN_PATH.
#
# Defaults for every plugin of a project may be set before the calls:
#   PNLIDAR_PLUGIN_OUTPUT_DIR    where the built plugins go
#   PNLIDAR_PLUGIN_INSTALL_DIR   where they install (relative: to CMAKE_INSTALL_PREFIX)
# OUTPUT_DIRECTORY and INSTALL_DESTINATION override them for one plugin; NO_INSTALL adds
# no install rule.
function(pnlidar_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "NO_INSTALL" "OUTPUT_DIRECTORY;INSTALL_DESTINATION"
                        "SOURCES;LIBRARIES;INCLUDES")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pnlidar_add_plugin(${name}): unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "pnlidar_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "pnlidar_add_plugin(${name}): the name must be lower_snake_case")
  endif()
  if(NOT TARGET pnlidar::framework)
    message(FATAL_ERROR "pnlidar_add_plugin(${name}): the target pnlidar::framework is not "
                        "defined here; call find_package(pnlidar CONFIG REQUIRED) first")
  endif()
  # In the pnlidar source tree pnlidar::framework is an alias of the real target; from an
  # installed package it is imported.
  get_target_property(_framework_imported pnlidar::framework IMPORTED)

  set(target "pnlidar_${name}")
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE pnlidar::framework ${ARG_LIBRARIES})
  if(ARG_INCLUDES)
    target_include_directories(${target} PRIVATE ${ARG_INCLUDES})
  endif()
  target_compile_definitions(${target} PRIVATE PNLIDAR_PLUGIN_MODULE
                             PNLIDAR_PLUGIN_NAME="${name}")
  target_link_options(${target} PRIVATE ${PNLIDAR_LINK_NO_UNDEFINED})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    CXX_STANDARD 20
    CXX_STANDARD_REQUIRED ON)

  # Where the built plugin goes. With neither an argument nor PNLIDAR_PLUGIN_OUTPUT_DIR the
  # property keeps CMake's default (CMAKE_LIBRARY_OUTPUT_DIRECTORY, else the current
  # binary directory).
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED PNLIDAR_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PNLIDAR_PLUGIN_OUTPUT_DIR}")
    # The built-in plugins, for what must run after all of them are built (the pipeline fuzzer).
    set_property(GLOBAL APPEND PROPERTY PNLIDAR_BUILTIN_PLUGIN_TARGETS ${target})
  endif()

  if(ARG_NO_INSTALL)
    return()
  endif()
  if(DEFINED CMAKE_INSTALL_LIBDIR)
    set(libdir "${CMAKE_INSTALL_LIBDIR}")
  else()
    set(libdir "lib")
  endif()
  if(ARG_INSTALL_DESTINATION)
    set(dest "${ARG_INSTALL_DESTINATION}")
  elseif(DEFINED PNLIDAR_PLUGIN_INSTALL_DIR)
    set(dest "${PNLIDAR_PLUGIN_INSTALL_DIR}")
  else()
    set(dest "${libdir}/pnlidar/plugins")
  endif()

  # How the installed plugin finds libpnlidar.so. (Loaded by the framework, it would find
  # it anyway: the dynamic loader reuses an already loaded library of the same soname. The
  # RUNPATH makes the file self-contained for ldd and for any other host.)
  if(NOT _framework_imported)
    # Built-in plugin: the framework installs to <prefix>/<libdir>. A relative path keeps
    # the installed tree relocatable.
    if(IS_ABSOLUTE "${dest}")
      set(rpath "${CMAKE_INSTALL_PREFIX}/${libdir}")
    else()
      file(RELATIVE_PATH rel "/pnlidar-prefix/${dest}" "/pnlidar-prefix/${libdir}")
      string(REGEX REPLACE "/+$" "" rel "${rel}")
      if(rel STREQUAL "")
        set(rpath "$ORIGIN")
      else()
        set(rpath "$ORIGIN/${rel}")
      endif()
    endif()
  else()
    # Third-party plugin: the framework is wherever the package was found. Nothing is
    # needed when that is a directory the loader searches anyway (/usr/lib, ...).
    get_target_property(_framework_file pnlidar::framework LOCATION)
    get_filename_component(_framework_dir "${_framework_file}" DIRECTORY)
    set(rpath "${_framework_dir}")
    foreach(_implicit IN LISTS CMAKE_PLATFORM_IMPLICIT_LINK_DIRECTORIES CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
      if(_implicit STREQUAL _framework_dir)
        set(rpath "")
      endif()
    endforeach()
  endif()
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${rpath}")
  install(TARGETS ${target} LIBRARY DESTINATION "${dest}")
endfunction()

# pnlidar_add_plugin_test(<name> PLUGIN <plugin name> SOURCES <src>... [LIBRARIES <lib>...])
#
# A GoogleTest executable for a plugin's stages, run through ctest. It loads the plugin the
# way a pipeline does (the built-in folder), so it depends on the plugin being built first.
function(pnlidar_add_plugin_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "PLUGIN" "SOURCES;LIBRARIES;USES")
  if(NOT ARG_SOURCES OR NOT ARG_PLUGIN)
    message(FATAL_ERROR "pnlidar_add_plugin_test(${name}): PLUGIN and SOURCES are required")
  endif()
  if(NOT COMMAND gtest_discover_tests)
    include(GoogleTest)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pnlidar::framework GTest::gtest_main ${ARG_LIBRARIES})
  add_dependencies(${name} pnlidar_${ARG_PLUGIN})
  if(ARG_USES)
    pnlidar_test_uses_plugins(${name} ${ARG_USES})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# pnlidar_test_uses_plugins(<test target> <plugin>...)
#
# The test loads other plugins at run time too (e.g. io_simulator, filters_ground_z): each is
# built before the test if it is built at all; a test must skip when one is left out. The
# plugin folders configure in any order, so the dependencies are added once all of them have
# (pnlidar_add_test_plugin_uses, called by the top-level CMakeLists after plugins/).
function(pnlidar_test_uses_plugins test)
  foreach(plugin IN LISTS ARGN)
    set_property(GLOBAL APPEND PROPERTY PNLIDAR_TEST_PLUGIN_USES "${test}=pnlidar_${plugin}")
  endforeach()
endfunction()

function(pnlidar_add_test_plugin_uses)
  get_property(uses GLOBAL PROPERTY PNLIDAR_TEST_PLUGIN_USES)
  foreach(use IN LISTS uses)
    string(REPLACE "=" ";" pair "${use}")
    list(GET pair 0 test)
    list(GET pair 1 plugin)
    if(TARGET ${test} AND TARGET ${plugin})
      add_dependencies(${test} ${plugin})
    endif()
  endforeach()
endfunction()

# pnlidar_core_library(<target>)
#
# The settings every plugin's framework-free core library shares: C++20, position-independent
# (it is linked into a MODULE), hidden symbols (they stay private to the plugin that links it),
# and warnings.
function(pnlidar_core_library target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
