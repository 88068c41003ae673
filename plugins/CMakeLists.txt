# Every plugin is one folder with its own CMakeLists.txt calling pnlidar_add_plugin().
# Adding a folder here is all it takes to build and install a new built-in plugin.
file(GLOB _pnlidar_plugin_lists CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt")
foreach(_list IN LISTS _pnlidar_plugin_lists)
  get_filename_component(_dir "${_list}" DIRECTORY)
  add_subdirectory("${_dir}")
endforeach()
