# Imported targets for the classifier libraries, found from Debian's split packages:
#   pnlidar::libsvm     libsvm-dev (no CMake config or pkg-config file of its own)
#   pnlidar::opencv_ml  libopencv-ml-dev; pnlidar::opencv_imgcodecs  libopencv-imgcodecs-dev
# OpenCV's own CMake config ships only with the full libopencv-dev (40-odd packages more),
# so the parts are found directly when it is absent.
include_guard(GLOBAL)

if(NOT TARGET pnlidar::libsvm)
  find_path(PNLIDAR_LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm)
  find_library(PNLIDAR_LIBSVM_LIBRARY svm)
  if(NOT PNLIDAR_LIBSVM_INCLUDE_DIR OR NOT PNLIDAR_LIBSVM_LIBRARY)
    message(FATAL_ERROR "pnlidar: LIBSVM not found; install the Debian package libsvm-dev")
  endif()
  add_library(pnlidar::libsvm UNKNOWN IMPORTED)
  set_target_properties(pnlidar::libsvm PROPERTIES
    IMPORTED_LOCATION "${PNLIDAR_LIBSVM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${PNLIDAR_LIBSVM_INCLUDE_DIR}")
endif()

function(_pnlidar_opencv_part part)
  if(TARGET pnlidar::opencv_${part})
    return()
  endif()
  find_path(PNLIDAR_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
  find_library(PNLIDAR_OPENCV_${part}_LIBRARY opencv_${part})
  if(NOT PNLIDAR_OPENCV_INCLUDE_DIR OR NOT PNLIDAR_OPENCV_${part}_LIBRARY)
    message(FATAL_ERROR "pnlidar: OpenCV's ${part} module not found; install the Debian package libopencv-${part}-dev")
  endif()
  add_library(pnlidar::opencv_${part} UNKNOWN IMPORTED)
  set_target_properties(pnlidar::opencv_${part} PROPERTIES
    IMPORTED_LOCATION "${PNLIDAR_OPENCV_${part}_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${PNLIDAR_OPENCV_INCLUDE_DIR}")
endfunction()

foreach(_part core imgproc imgcodecs ml)
  _pnlidar_opencv_part(${_part})
endforeach()
set_property(TARGET pnlidar::opencv_ml PROPERTY INTERFACE_LINK_LIBRARIES pnlidar::opencv_core)
set_property(TARGET pnlidar::opencv_imgproc PROPERTY INTERFACE_LINK_LIBRARIES pnlidar::opencv_core)
set_property(TARGET pnlidar::opencv_imgcodecs PROPERTY INTERFACE_LINK_LIBRARIES pnlidar::opencv_imgproc)
