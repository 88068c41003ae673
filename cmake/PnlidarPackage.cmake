# Installs the CMake package that third-party plugins build against:
#   find_package(pnlidar CONFIG REQUIRED)
#   pnlidar_add_plugin(my_stage SOURCES my_stage.cpp)
# (examples/third_party_plugin is a complete project.) The installed layout is
#   <prefix>/bin/pnlidar                    the CLI; RUNPATH $ORIGIN/../<libdir>
#   <prefix>/<libdir>/libpnlidar.so         pnlidar::framework
#   <prefix>/<libdir>/pnlidar/plugins/      built-in plugins, found relative to the library
#   <prefix>/<includedir>/pnlidar/          public headers
#   <prefix>/<libdir>/cmake/pnlidar/        this package
include(CMakePackageConfigHelpers)
set(PNLIDAR_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/pnlidar")

# The built-in plugin folder exists in every install, even with no plugin in it yet, so
# that third-party plugins may be installed there.
install(DIRECTORY DESTINATION "${PNLIDAR_PLUGIN_INSTALL_DIR}")

install(EXPORT pnlidarTargets NAMESPACE pnlidar:: DESTINATION "${PNLIDAR_CMAKE_INSTALL_DIR}")
# Generated into a folder of its own: the build tree is not a usable package (there is no
# pnlidarTargets.cmake there), so nothing should look as if it were one.
set(_pnlidar_package_dir "${CMAKE_CURRENT_BINARY_DIR}/cmake/package")
configure_package_config_file(cmake/pnlidarConfig.cmake.in
  "${_pnlidar_package_dir}/pnlidarConfig.cmake"
  INSTALL_DESTINATION "${PNLIDAR_CMAKE_INSTALL_DIR}"
  PATH_VARS PNLIDAR_PLUGIN_INSTALL_DIR CMAKE_INSTALL_BINDIR CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_INCLUDEDIR)
# The loader refuses plugins built for another major.minor version, hence SameMinorVersion.
write_basic_package_version_file("${_pnlidar_package_dir}/pnlidarConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  "${_pnlidar_package_dir}/pnlidarConfig.cmake"
  "${_pnlidar_package_dir}/pnlidarConfigVersion.cmake"
  cmake/PnlidarPlugin.cmake
  DESTINATION "${PNLIDAR_CMAKE_INSTALL_DIR}")
unset(_pnlidar_package_dir)
