# The sweep's own code: reading and expanding sweep files, the cells' records, the executors.
add_library(pnlidar_sweep STATIC
  sweep/sweep_parse.cpp sweep/sweep_cells.cpp sweep/sweep_check.cpp sweep/metric_path.cpp
  sweep/cell_record.cpp sweep/local_executor.cpp sweep/slurm_executor.cpp sweep/sweep_progress.cpp
  sweep/metric_check.cpp)
target_include_directories(pnlidar_sweep PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pnlidar_sweep PUBLIC pnlidar::framework nlohmann_json::nlohmann_json fmt::fmt)
set_target_properties(pnlidar_sweep PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(pnlidar main.cpp inspect_commands.cpp run_command.cpp convert_commands.cpp train_command.cpp progress.cpp
  sweep_command.cpp report_command.cpp view_command.cpp)
target_link_libraries(pnlidar PRIVATE pnlidar::framework pnlidar_sweep CLI11::CLI11)
# Installed, the tool finds libpnlidar.so relative to itself, under whatever prefix the tree
# is installed to (and the framework then finds its plugins relative to the library).
file(RELATIVE_PATH _pnlidar_bin_to_lib "/pnlidar-prefix/${CMAKE_INSTALL_BINDIR}"
     "/pnlidar-prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(pnlidar PROPERTIES
  INSTALL_RPATH "$ORIGIN/${_pnlidar_bin_to_lib}"
  EXPORT_NAME cli)
install(TARGETS pnlidar EXPORT pnlidarTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Shipped pipelines and scenarios, so `pnlidar simulate tiny` works from an installed tree.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/pipelines/" DESTINATION "${CMAKE_INSTALL_DATADIR}/pnlidar/pipelines")
target_compile_definitions(pnlidar PRIVATE PNLIDAR_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# The report script, so `pnlidar report` works from an installed tree.
install(FILES "${PROJECT_SOURCE_DIR}/tools/sweep_report.py" DESTINATION "${CMAKE_INSTALL_DATADIR}/pnlidar/tools")
