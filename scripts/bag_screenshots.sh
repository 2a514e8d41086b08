#!/usr/bin/env bash
# RViz screenshots of an experiment bag at chosen times, rendered offscreen (make screenshots).
#   scripts/bag_screenshots.sh BAG VEHICLE OUT_DIR T1 [T2 ...]
# For each time T [s into the bag]: its own ROS master on a free port, inspect.launch playing the
# bag from T-8 s to T (then holding), RViz with config/rviz/inspect.rviz under Xvfb
# (scripts/rviz_screenshot.sh), OUT_DIR/rviz_<T>s.png. Everything started is stopped afterwards.
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 BAG VEHICLE OUT_DIR T1 [T2 ...]" >&2; exit 2; }
bag=$(realpath "$1"); vehicle=$2; out=$3; shift 3
[ -f "$bag" ] || { echo "bag_screenshots: no such bag '$bag'" >&2; exit 1; }
mkdir -p "$out"
here=$(cd "$(dirname "$0")" && pwd)
export PATH=/usr/bin:$PATH
for t in "$@"; do
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://127.0.0.1:$port
  start=$(/usr/bin/python3 -c "print(max(0.0, $t - 8.0))")
  dur=$(/usr/bin/python3 -c "print($t - $start if $t - $start > 0 else 0.1)")
  roslaunch -p "$port" auriga_bringup inspect.launch bag:="$bag" vehicle:="$vehicle" \
    start:="$start" duration:="$dur" rviz:=false > "$out/inspect_${t}s.log" 2>&1 &
  launch_pid=$!
  sleep 4
  if bash "$here/rviz_screenshot.sh" "$here/../config/rviz/inspect.rviz" "$out/rviz_${t}s.png" 14; then
    echo "bag_screenshots: $out/rviz_${t}s.png (t = $t s)"
  else
    echo "bag_screenshots: screenshot at t = $t s failed (see $out/rviz_${t}s.png.rviz.log)" >&2
    kill -INT "$launch_pid" 2>/dev/null || true; wait "$launch_pid" 2>/dev/null || true
    exit 1
  fi
  kill -INT "$launch_pid" 2>/dev/null || true
  wait "$launch_pid" 2>/dev/null || true
done
