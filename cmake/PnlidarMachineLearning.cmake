# Imported targets for the classifier libraries, found from Debian's split packages:
#   pnlidar::libsvm     libsvm-dev (no CMake config or pkg-config file of its own)
#   pnlidar::opencv_ml  libopencv-ml-dev; pnlidar::opencv_imgcodecs  libopencv-imgcodecs-dev
# OpenCV's own CMake config ships only with the full libopencv-dev (40-odd packages more),
# so the parts are found directly when it is absent.
include_guard(GLOBAL)

# Each is looked for only when a folder that is built asks for it, so a tree configured with
# the classifiers (or every OpenCV user) disabled needs neither package:
#   pnlidar_require_libsvm()              pnlidar::libsvm
#   pnlidar_require_opencv(<part>...)     pnlidar::opencv_<part> (core, imgproc, imgcodecs, ml)

function(pnlidar_require_libsvm)
  if(TARGET pnlidar::libsvm)
    return()
  endif()
  find_path(PNLIDAR_LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm)
  find_library(PNLIDAR_LIBSVM_LIBRARY svm)
  if(NOT PNLIDAR_LIBSVM_INCLUDE_DIR OR NOT PNLIDAR_LIBSVM_LIBRARY)
    message(FATAL_ERROR "pnlidar: LIBSVM not found (needed by ${CMAKE_CURRENT_SOURCE_DIR}); install the Debian "
                        "package libsvm-dev, or disable the folder with -DPNLIDAR_DISABLE_PLUGINS=...")
  endif()
  add_library(pnlidar::libsvm UNKNOWN IMPORTED GLOBAL)
  set_target_properties(pnlidar::libsvm PROPERTIES
    IMPORTED_LOCATION "${PNLIDAR_LIBSVM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${PNLIDAR_LIBSVM_INCLUDE_DIR}")
endfunction()

function(_pnlidar_opencv_part part)
  if(TARGET pnlidar::opencv_${part})
    return()
  endif()
  find_path(PNLIDAR_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
  find_library(PNLIDAR_OPENCV_${part}_LIBRARY opencv_${part})
  if(NOT PNLIDAR_OPENCV_INCLUDE_DIR OR NOT PNLIDAR_OPENCV_${part}_LIBRARY)
    message(FATAL_ERROR "pnlidar: OpenCV's ${part} module not found (needed by ${CMAKE_CURRENT_SOURCE_DIR}); install "
                        "the Debian package libopencv-${part}-dev, or disable the folder with -DPNLIDAR_DISABLE_PLUGINS=...")
  endif()
  add_library(pnlidar::opencv_${part} UNKNOWN IMPORTED GLOBAL)
  set_target_properties(pnlidar::opencv_${part} PROPERTIES
    IMPORTED_LOCATION "${PNLIDAR_OPENCV_${part}_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${PNLIDAR_OPENCV_INCLUDE_DIR}")
endfunction()

# The parts asked for, with the parts they build on (ml and imgproc on core, imgcodecs on imgproc).
function(pnlidar_require_opencv)
  foreach(part IN LISTS ARGN)
    if(part STREQUAL "imgcodecs")
      pnlidar_require_opencv(imgproc)
    elseif(part STREQUAL "ml" OR part STREQUAL "imgproc")
      pnlidar_require_opencv(core)
    endif()
    if(TARGET pnlidar::opencv_${part})
      continue()
    endif()
    _pnlidar_opencv_part(${part})
    if(part STREQUAL "imgcodecs")
      set_property(TARGET pnlidar::opencv_imgcodecs PROPERTY INTERFACE_LINK_LIBRARIES pnlidar::opencv_imgproc)
    elseif(part STREQUAL "ml" OR part STREQUAL "imgproc")
      set_property(TARGET pnlidar::opencv_${part} PROPERTY INTERFACE_LINK_LIBRARIES pnlidar::opencv_core)
    endif()
  endforeach()
endfunction()
