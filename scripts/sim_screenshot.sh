#!/usr/bin/env bash
# Screenshot of the running simulation in RViz, for a machine with no display:
#   scripts/sim_screenshot.sh [VEHICLE] [OUT.png] [SECONDS]
# VEHICLE: a name in config/vehicles or a YAML path (default auriga_off_on); OUT.png default
# out/rviz_VEHICLE.png; SECONDS of RViz time before the grab (default 10).
# Needs the workspace's setup.bash sourced (the Makefile does it). Starts
# `roslaunch auriga_bringup simulation.launch` with its own ROS master on a free port (so that it
# never disturbs another master), waits for the simulator's topics, runs
# scripts/rviz_screenshot.sh with config/rviz/simulation.rviz, and stops what it started.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
vehicle=${1:-auriga_off_on}
out=${2:-$root/out/rviz_$(basename "$vehicle" .yaml).png}
wait_s=${3:-10}
die() {
  echo "sim_screenshot: $*" >&2
  exit 1
}
export PATH=/usr/bin:$PATH
command -v roslaunch >/dev/null 2>&1 || die "roslaunch not found (run scripts/install_deps.sh)"
rospack find auriga_bringup >/dev/null 2>&1 ||
  die "package auriga_bringup not found: source catkin_ws/devel/setup.bash first"
mkdir -p "$(dirname "$out")"

port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$port
log="$out.sim.log"
sim_pid=""
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -n "$sim_pid" ] && kill -0 "$sim_pid" 2>/dev/null; then
    kill -INT "$sim_pid" 2>/dev/null || true  # roslaunch stops its nodes and its master
    for _ in $(seq 1 50); do kill -0 "$sim_pid" 2>/dev/null || break; sleep 0.3; done
    kill -TERM "$sim_pid" 2>/dev/null || true
  fi
  wait 2>/dev/null || true
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# setsid: its own process group, so that a terminal's Ctrl-C reaches it only through cleanup().
setsid roslaunch -p "$port" auriga_bringup simulation.launch vehicle:="$vehicle" rviz:=false \
  >"$log" 2>&1 &
sim_pid=$!
has_camera() {  # (not a pipe into grep -q: with pipefail, rostopic's SIGPIPE would fail it)
  local topics
  topics=$(timeout 5 rostopic list 2>/dev/null) || return 1
  grep -qx '/rear_camera/image_raw' <<<"$topics"
}
ready=false
for _ in $(seq 1 100); do
  kill -0 "$sim_pid" 2>/dev/null || die "the simulation exited; its log ($log):
$(tail -n 20 "$log")"
  if has_camera; then
    ready=true
    break
  fi
  sleep 0.3
done
$ready || die "no /rear_camera/image_raw after 100 tries; the simulation's log: $log"
"$here/rviz_screenshot.sh" "$root/config/rviz/simulation.rviz" "$out" "$wait_s"
