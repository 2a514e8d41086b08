#!/usr/bin/env bash
# Installs every Debian package the project needs, only when one is missing (idempotent).
# Uses sudo only when not root. Debian 12 ships ROS 1 itself; there is no /opt/ros.
set -euo pipefail

PACKAGES=(
  # build tools
  build-essential cmake catkin clang-format
  # ROS 1 (Debian's own packages)
  ros-desktop-dev python3-rostest python3-roslaunch python3-rosbag librosbag-dev
  libnodelet-dev libtf2-ros-dev libtf2-geometry-msgs-dev libcv-bridge-dev topic-tools libtopic-tools-dev
  libimage-transport-dev ros-robot-state-publisher libdiagnostic-updater-dev
  # libraries
  libmrpt-dev libmrpt-ros1bridge-dev libopencv-dev libopencv-contrib-dev libeigen3-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev
  # analysis, plots, headless rendering
  python3-numpy python3-matplotlib python3-yaml python3-opencv python3-pyqt5 xvfb imagemagick
  # the validation campaign's cluster (Dask)
  python3-distributed
  # two-host tests (network namespaces, link faults, firewall) and fuzzing (libFuzzer + sanitizers)
  iproute2 nftables clang-14 libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[deps] all ${#PACKAGES[@]} Debian packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "[deps] installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q "${missing[@]}"
echo "[deps] done"
