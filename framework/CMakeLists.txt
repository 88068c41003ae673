configure_file(include/pnlidar/version.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/include/pnlidar/version.h" @ONLY)

# Where the shipped pipelines and scenarios are installed, relative to the library's folder
# (tools/pnlidar installs pipelines/ to <datadir>/pnlidar/pipelines).
file(RELATIVE_PATH _pnlidar_libdir_to_pipelines "${CMAKE_INSTALL_FULL_LIBDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/pnlidar/pipelines")

add_library(pnlidar_framework SHARED
  src/diagnostics.cpp
  src/params.cpp
  src/contract.cpp
  src/stage.cpp
  src/plugin_loader.cpp
  src/yaml_tree.cpp
  src/pipeline_parse.cpp
  src/pipeline_validate.cpp
  src/executor.cpp
  src/resources.cpp
  src/tasks.cpp
  src/log.cpp
  src/metrics_io.cpp
  src/types_json.cpp
  src/shipped_files.cpp
  src/feature_set.cpp
  src/sequence_range.cpp
  src/testing/stage_harness.cpp
)
add_library(pnlidar::framework ALIAS pnlidar_framework)
target_include_directories(pnlidar_framework PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# The public headers need C++20 (concepts); consumers of the installed package get it too.
target_compile_features(pnlidar_framework PUBLIC cxx_std_20)
# Eigen, fmt, nlohmann-json and Boost.DLL's alias macro appear in public headers; their settings travel with the
# framework target so that every plugin is built the way the framework was.
target_link_libraries(pnlidar_framework
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads Boost::headers
  PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(pnlidar_framework
  PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE PNLIDAR_BUILDING_FRAMEWORK
          PNLIDAR_PLUGIN_SUBDIR="${PNLIDAR_PLUGIN_SUBDIR}"
          PNLIDAR_LIBDIR_TO_PIPELINES="${_pnlidar_libdir_to_pipelines}"
          PNLIDAR_SOURCE_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")
set_target_properties(pnlidar_framework PROPERTIES
  OUTPUT_NAME pnlidar
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME framework)
target_link_options(pnlidar_framework PRIVATE ${PNLIDAR_LINK_NO_UNDEFINED})

# (The include directory reaches the export through INSTALL_INTERFACE above.)
install(TARGETS pnlidar_framework EXPORT pnlidarTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/pnlidar DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/pnlidar/version.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pnlidar)

# Include paths only, for framework-free cores whose tests use header-only test helpers
# (pnlidar/testing/scratch_dir.h) without linking the framework.
add_library(pnlidar_headers INTERFACE)
add_library(pnlidar::headers ALIAS pnlidar_headers)
target_include_directories(pnlidar_headers INTERFACE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
