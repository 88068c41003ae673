# ROS 1 (Debian 12's roscpp, tf2_ros and message packages): the live node pnlidar_ros and the
# io/ros plugins. On by default when the packages are found; -DPNLIDAR_WITH_ROS=OFF leaves
# them out, ON makes their absence an error.
set(PNLIDAR_WITH_ROS "AUTO" CACHE STRING "Build the ROS 1 node and plugins: AUTO, ON or OFF")
set_property(CACHE PNLIDAR_WITH_ROS PROPERTY STRINGS AUTO ON OFF)

set(PNLIDAR_ROS_FOUND OFF)
if(NOT PNLIDAR_WITH_ROS STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(PNLIDAR_ROSCPP QUIET IMPORTED_TARGET roscpp)
    pkg_check_modules(PNLIDAR_TF2_ROS QUIET IMPORTED_TARGET tf2_ros)
  endif()
  # Each piece and the Debian package that brings it.
  set(_ros_missing)
  if(NOT PNLIDAR_ROSCPP_FOUND)
    list(APPEND _ros_missing libroscpp-dev)
  endif()
  if(NOT PNLIDAR_TF2_ROS_FOUND)
    list(APPEND _ros_missing libtf2-ros-dev)
  endif()
  foreach(_header_package IN ITEMS "sensor_msgs/PointCloud2.h=libsensor-msgs-dev"
          "visualization_msgs/MarkerArray.h=libvisualization-msgs-dev" "nav_msgs/Odometry.h=libnav-msgs-dev"
          "tf2_msgs/TFMessage.h=libtf2-msgs-dev")
    string(REPLACE "=" ";" _pair "${_header_package}")
    list(GET _pair 0 _header)
    list(GET _pair 1 _package)
    string(MAKE_C_IDENTIFIER "PNLIDAR_ROS_${_header}" _var)
    find_path(${_var} NAMES "${_header}")
    if(NOT ${_var})
      list(APPEND _ros_missing ${_package})
    endif()
  endforeach()
  if(_ros_missing)
    if(PNLIDAR_WITH_ROS STREQUAL "ON")
      message(FATAL_ERROR "pnlidar: PNLIDAR_WITH_ROS=ON but ROS 1 is missing: apt-get install ${_ros_missing}")
    endif()
    message(WARNING "pnlidar: ROS 1 not found (apt-get install ${_ros_missing}); pnlidar_ros, sources.ros "
                    "and sinks.ros are not built")
  else()
    set(PNLIDAR_ROS_FOUND ON)
  endif()
endif()
