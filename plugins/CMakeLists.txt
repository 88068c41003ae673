# Every plugin is one folder with its own CMakeLists.txt calling pnlidar_add_plugin().
# Adding a folder here is all it takes to build and install a new built-in plugin.
set(PNLIDAR_DISABLE_PLUGINS "" CACHE STRING
    "Plugin folders not to build, relative to plugins/ (e.g. \"io/velodyne;io/pcd\")")
file(GLOB _pnlidar_plugin_lists CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt")
list(SORT _pnlidar_plugin_lists)
foreach(_list IN LISTS _pnlidar_plugin_lists)
  get_filename_component(_dir "${_list}" DIRECTORY)
  file(RELATIVE_PATH _rel "${CMAKE_CURRENT_SOURCE_DIR}" "${_dir}")
  if(_rel IN_LIST PNLIDAR_DISABLE_PLUGINS)
    message(STATUS "pnlidar: plugin ${_rel} disabled (PNLIDAR_DISABLE_PLUGINS)")
    continue()
  endif()
  add_subdirectory("${_dir}")
endforeach()
