# pnlidar_ros: the ROS 1 node (built when cmake/PnlidarRos.cmake finds ROS), and what makes
# it a ROS package for roslaunch: package.xml, the launch file and the RViz config. In the
# build tree that package is ${CMAKE_BINARY_DIR}/ros/pnlidar (ROS_PACKAGE_PATH=build/ros);
# installed, it is <prefix>/share/pnlidar (ROS_PACKAGE_PATH=<prefix>/share).
# node_params.cpp is the ROS side, C++17 (ROS 1's messages do not compile as C++20).
add_library(pnlidar_ros_node_params STATIC node_params.cpp)
set_target_properties(pnlidar_ros_node_params PROPERTIES CXX_STANDARD 17)
target_link_libraries(pnlidar_ros_node_params PUBLIC PkgConfig::PNLIDAR_ROSCPP)
add_executable(pnlidar_ros main.cpp)
target_link_libraries(pnlidar_ros PRIVATE pnlidar::framework pnlidar_ros_node_params)
file(RELATIVE_PATH _ros_bin_to_lib "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(pnlidar_ros PROPERTIES INSTALL_RPATH "$ORIGIN/${_ros_bin_to_lib}")
install(TARGETS pnlidar_ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(_package "${CMAKE_BINARY_DIR}/ros/pnlidar")
configure_file(package.xml.in "${_package}/package.xml" @ONLY)
file(MAKE_DIRECTORY "${_package}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/pipelines" "${_package}/pipelines" SYMBOLIC)
add_custom_command(TARGET pnlidar_ros POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink "$<TARGET_FILE:pnlidar_ros>" "${_package}/pnlidar_ros")

install(FILES "${_package}/package.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/pnlidar")
file(RELATIVE_PATH _share_to_bin "/p/${CMAKE_INSTALL_DATADIR}/pnlidar" "/p/${CMAKE_INSTALL_BINDIR}/pnlidar_ros")
install(CODE "file(CREATE_LINK \"${_share_to_bin}\"
  \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/pnlidar/pnlidar_ros\" SYMBOLIC)")
