# -DPNLIDAR_FUZZ=ON (clang only; `tools/fuzz.sh` sets it up): the whole tree is instrumented
# for libFuzzer's coverage (-fsanitize=fuzzer-no-link) and the targets of tests/fuzz link
# libFuzzer itself. Without it the same targets build with a plain driver (replay and random
# mutations, tests/fuzz/standalone_main.cpp) for the default test suite.
option(PNLIDAR_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
if(PNLIDAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PNLIDAR_FUZZ needs clang (libFuzzer): configure with CXX=clang++-15, or use tools/fuzz.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  enable_testing()  # the fuzz targets are tests too, with or without the rest of the suite
  message(STATUS "pnlidar: libFuzzer coverage instrumentation on")
endif()
