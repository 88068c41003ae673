add_executable(pnlidar main.cpp inspect_commands.cpp run_command.cpp convert_commands.cpp train_command.cpp progress.cpp)
target_link_libraries(pnlidar PRIVATE pnlidar::framework CLI11::CLI11)
# Installed, the tool finds libpnlidar.so relative to itself, under whatever prefix the tree
# is installed to (and the framework then finds its plugins relative to the library).
file(RELATIVE_PATH _pnlidar_bin_to_lib "/pnlidar-prefix/${CMAKE_INSTALL_BINDIR}"
     "/pnlidar-prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(pnlidar PROPERTIES
  INSTALL_RPATH "$ORIGIN/${_pnlidar_bin_to_lib}"
  EXPORT_NAME cli)
install(TARGETS pnlidar EXPORT pnlidarTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(pnlidar PRIVATE PNLIDAR_SOURCE_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")
# Shipped pipelines and scenarios, so `pnlidar simulate tiny` works from an installed tree.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/pipelines/" DESTINATION "${CMAKE_INSTALL_DATADIR}/pnlidar/pipelines")
