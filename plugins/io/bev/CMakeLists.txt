# sinks.bev: bird's-eye pictures of a pipeline. The core draws with OpenCV (imgproc); the
# stage writes PNGs (imgcodecs) and, where Debian's libopencv-videoio-dev is installed, MP4s.

include(PnlidarMachineLearning)  # pnlidar::opencv_imgproc, pnlidar::opencv_imgcodecs

add_library(pnlidar_bev_core STATIC core/bev_renderer.cpp core/scene_file.cpp)
target_include_directories(pnlidar_bev_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pnlidar_bev_core PUBLIC pnlidar::opencv_imgproc PRIVATE nlohmann_json::nlohmann_json)
pnlidar_core_library(pnlidar_bev_core)

find_library(PNLIDAR_OPENCV_videoio_LIBRARY opencv_videoio)
set(_bev_libraries pnlidar_bev_core pnlidar::opencv_imgcodecs)
if(PNLIDAR_OPENCV_videoio_LIBRARY)
  list(APPEND _bev_libraries "${PNLIDAR_OPENCV_videoio_LIBRARY}")
else()
  message(STATUS "pnlidar: OpenCV videoio not found (libopencv-videoio-dev): sinks.bev writes PNGs only")
endif()
pnlidar_add_plugin(io_bev SOURCES bev_stage.cpp bev_scenes_source.cpp LIBRARIES ${_bev_libraries})
if(PNLIDAR_OPENCV_videoio_LIBRARY)
  target_compile_definitions(pnlidar_io_bev PRIVATE PNLIDAR_BEV_VIDEO=1)
endif()

if(PNLIDAR_BUILD_TESTS)
  add_executable(bev_core_test tests/bev_renderer_test.cpp tests/scene_file_test.cpp)
  target_link_libraries(bev_core_test PRIVATE pnlidar_bev_core GTest::gtest_main)
  gtest_discover_tests(bev_core_test DISCOVERY_TIMEOUT 60)
  pnlidar_add_plugin_test(bev_stage_test PLUGIN io_bev SOURCES tests/bev_stage_test.cpp)
  target_link_libraries(bev_stage_test PRIVATE pnlidar::opencv_imgcodecs)
  if(PNLIDAR_OPENCV_videoio_LIBRARY)
    target_compile_definitions(bev_stage_test PRIVATE PNLIDAR_BEV_VIDEO=1)
  endif()
endif()
