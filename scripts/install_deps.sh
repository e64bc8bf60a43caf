#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the tools need. Idempotent, no prompts.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build ccache git pkg-config
  libtinyxml2-dev nlohmann-json3-dev libyaml-cpp-dev libeigen3-dev
  libopencv-dev libceres-dev liboctomap-dev
  libtorch-dev python3-torch python3-opencv
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  clang-format clang-tidy clang libclang-rt-14-dev
  libroscpp-dev librosbag-dev libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev
  libnav-msgs-dev libvisualization-msgs-dev
  ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-nav-msgs ros-visualization-msgs
  python3-gencpp python3-genpy python3-roslaunch python3-rostopic python3-rosbag
  python3-rosnode python3-rostest rosbash
  chromium
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "install_deps: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
