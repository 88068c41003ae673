#pragma once

// The build settings that must agree between the framework and a plugin for objects to
// pass between them safely. It is compiled into both from the same text, so a difference
// means the two were built differently, and the loader refuses the plugin naming both.

#include <Eigen/Core>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#define PNLIDAR_FP_STR2(x) #x
#define PNLIDAR_FP_STR(x) PNLIDAR_FP_STR2(x)

#if defined(__clang__)
#define PNLIDAR_FP_COMPILER "clang-" PNLIDAR_FP_STR(__clang_major__)
#elif defined(__GNUC__)
#define PNLIDAR_FP_COMPILER "gcc-" PNLIDAR_FP_STR(__GNUC__)
#else
#define PNLIDAR_FP_COMPILER "unknown"
#endif

#if defined(_GLIBCXX_DEBUG)
#define PNLIDAR_FP_GLIBCXX_DEBUG "1"
#else
#define PNLIDAR_FP_GLIBCXX_DEBUG "0"
#endif

#if defined(__AVX__)
#define PNLIDAR_FP_AVX "1"
#else
#define PNLIDAR_FP_AVX "0"
#endif

#define PNLIDAR_BUILD_FINGERPRINT                                                     \
  PNLIDAR_FP_COMPILER ";cxx11abi=" PNLIDAR_FP_STR(_GLIBCXX_USE_CXX11_ABI)              \
  ";glibcxx_debug=" PNLIDAR_FP_GLIBCXX_DEBUG                                           \
  ";eigen=" PNLIDAR_FP_STR(EIGEN_WORLD_VERSION) "." PNLIDAR_FP_STR(EIGEN_MAJOR_VERSION) \
  ";eigen_max_align=" PNLIDAR_FP_STR(EIGEN_MAX_ALIGN_BYTES)                            \
  ";eigen_static_align=" PNLIDAR_FP_STR(EIGEN_MAX_STATIC_ALIGN_BYTES)                  \
  ";avx=" PNLIDAR_FP_AVX                                                               \
  ";json=" PNLIDAR_FP_STR(NLOHMANN_JSON_VERSION_MAJOR) "." PNLIDAR_FP_STR(NLOHMANN_JSON_VERSION_MINOR) \
  ";fmt=" PNLIDAR_FP_STR(FMT_VERSION)
