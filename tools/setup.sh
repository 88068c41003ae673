#!/usr/bin/env bash
# Sets up a Debian 12 machine for pnlidar and builds it: installs the missing apt
# packages, configures with CMake + Ninja and builds everything into ./build (or
# $PNLIDAR_BUILD_DIR). Safe to run again: it only does what is not done yet.
# For other builds of the tree (tools/test.sh --sanitize, tools/fuzz.sh): PNLIDAR_CMAKE_ARGS
# adds -D options at the first configure, PNLIDAR_EXTRA_PACKAGES more apt packages and
# PNLIDAR_BUILD_TARGETS builds only those targets.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNLIDAR_BUILD_DIR:-$root/build}"

# Every dependency is a Debian 12 package.
packages=(
  g++ cmake ninja-build pkg-config python3
  libboost-dev libyaml-cpp-dev libeigen3-dev libfmt-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpcl-dev libpcap-dev librosbag-storage-dev libsqlite3-dev
  libsvm-dev libopencv-ml-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  python3-matplotlib
  slurmctld slurmd slurm-client munge
  ros-core-dev libroscpp-dev libsensor-msgs-dev libvisualization-msgs-dev libgeometry-msgs-dev
  libnav-msgs-dev libtf2-ros-dev librosbag-dev python3-rosbag python3-rostopic
)

# shellcheck disable=SC2206  # a space-separated list
packages+=(${PNLIDAR_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "pnlidar setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build/build.ninja" ]; then
  # shellcheck disable=SC2086  # PNLIDAR_CMAKE_ARGS: more -D options, split on spaces
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${PNLIDAR_CMAKE_ARGS:-}
fi
# shellcheck disable=SC2086  # PNLIDAR_BUILD_TARGETS: target names, split on spaces
cmake --build "$build" --parallel "$(nproc)" ${PNLIDAR_BUILD_TARGETS:+--target $PNLIDAR_BUILD_TARGETS}
