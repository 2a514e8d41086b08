#!/usr/bin/env bash
# The stack from an install space alone, as a vehicle computer is deployed: `catkin_make install`
# of the built workspace staged into a temporary folder (DESTDIR: the objects of `make build` are
# reused, nothing is compiled twice), then, in an environment that knows only that folder and
# Debian's ROS (no source tree, no devel space, and the install prefix baked into the files does
# not exist, so the install space must also be relocatable through its setup.bash):
#   1. compute_limits on an installed vehicle file,
#   2. one short lane experiment (simulator, wheel, driver, ADAS, laser_odom, recorder, referee)
#      from the installed launch file and config, to its time limit,
#   3. analyze_bag on the run's bag.
#   install_test.sh [--junit FILE] [--keep]      (--keep leaves the staged install and the run)
# Each step is a JUnit case; exits non-zero when one fails. Needs `make build` first.
set -uo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
junit=""; keep=false
while [ $# -gt 0 ]; do
  case "$1" in
    --junit) junit="$2"; shift ;;
    --keep) keep=true ;;
    *) echo "install_test.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

tmp=$(mktemp -d /tmp/auriga_install_test.XXXXXX)
stage="$tmp/stage"
work="$tmp/run"
mkdir -p "$work"
$keep || trap 'rm -rf "$tmp"' EXIT

names=(); results=(); messages=(); times=()
record() {  # name rc message seconds
  names+=("$1"); results+=("$2"); messages+=("$3"); times+=("$4")
  if [ "$2" -eq 0 ]; then echo "[install] ok: $1 (${4} s)"; else echo "[install] FAILED: $1: $3"; fi
}
write_junit() {
  [ -n "$junit" ] || return 0
  mkdir -p "$(dirname "$junit")"
  local i fails=0
  for i in "${!names[@]}"; do [ "${results[$i]}" -ne 0 ] && fails=$((fails + 1)); done
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"install_space\" tests=\"${#names[@]}\" failures=\"$fails\">"
    for i in "${!names[@]}"; do
      echo -n "  <testcase classname=\"install_space\" name=\"${names[$i]}\" time=\"${times[$i]}\">"
      if [ "${results[$i]}" -ne 0 ]; then
        printf '<failure message="%s"/>' "$(echo "${messages[$i]}" | sed 's/&/\&amp;/g; s/"/\&quot;/g; s/</\&lt;/g')"
      fi
      echo "</testcase>"
    done
    echo "</testsuite>"
  } > "$junit"
}

# --- catkin_make install, staged ------------------------------------------------------------------
echo "[install] catkin_make install staged into $stage"
t0=$SECONDS
(export PATH=/usr/bin:$PATH DESTDIR="$stage"; cd catkin_ws &&
  catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON \
    -j"${JOBS:-2}" install) \
  > "$tmp/install.log" 2>&1
rc=$?
prefix=$(find "$stage" -name setup.bash -path '*/install/setup.bash' -printf '%h\n' 2>/dev/null | head -n 1)
[ $rc -eq 0 ] && [ -z "$prefix" ] && rc=1
record "catkin_make_install" $rc "catkin_make install exited $rc or wrote no setup.bash (log: $tmp/install.log; --keep keeps it)" $((SECONDS - t0))
if [ $rc -ne 0 ]; then tail -n 30 "$tmp/install.log"; write_junit; exit 1; fi
installed_prefix=${prefix#"$stage"}
[ -e "$installed_prefix" ] && echo "[install] note: $installed_prefix exists too; the checks use $prefix only"

# Nothing installed may point back into the source tree or the devel space.
leaks=$(grep -rIl -e "$repo/catkin_ws/src" -e "$repo/config" -e "$repo/catkin_ws/devel" "$prefix" 2>/dev/null |
        grep -v -e '\.cmake$' -e '/cmake/' | head -n 5)
record "no_source_paths" "$([ -z "$leaks" ] && echo 0 || echo 1)" "installed files name the source tree: $leaks" 0

# An environment with only Debian's ROS and the install space: a fresh login's PATH, no ROS_*.
in_install() {
  env -i HOME="$work/home" PATH=/usr/bin:/bin LANG=C.UTF-8 AURIGA_BAGS="$work/bags" \
    ROS_HOME="$work/ros_home" ROS_LOG_DIR="$work/ros_home/log" \
    bash -c "source '$prefix/setup.bash' && cd '$work' && $1"
}
mkdir -p "$work/home"

# --- 1. compute_limits --------------------------------------------------------------------------
t0=$SECONDS
out=$(in_install 'rosrun auriga_trailers compute_limits "$(rospack find auriga_bringup)/config/vehicles/auriga_off_on.yaml" --json' 2>&1)
rc=$?
if [ $rc -eq 0 ] && ! echo "$out" | /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["backward"]["limit"] > 0' 2>/dev/null; then
  rc=1
fi
record "compute_limits" $rc "compute_limits from the install space: $(echo "$out" | tail -n 3 | tr '\n' ' ')" $((SECONDS - t0))
in_install 'rospack find auriga_bringup' > "$work/bringup_path.txt" 2>&1
case "$(cat "$work/bringup_path.txt")" in
  "$prefix"/*) record "packages_from_prefix" 0 "" 0 ;;
  *) record "packages_from_prefix" 1 "auriga_bringup found at $(cat "$work/bringup_path.txt"), not in $prefix" 0 ;;
esac

# --- 2. one short lane experiment ------------------------------------------------------------------
t0=$SECONDS
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
bag_dir="$work/bags/install_run"
in_install "export ROS_MASTER_URI=http://127.0.0.1:$port; timeout 300 roslaunch -p $port auriga_bringup lane_experiment.launch vehicle:=auriga_off_on direction:=reverse driver:=sim rate:=0 max_duration:=25 bag_dir:=$bag_dir" \
  > "$work/lane_experiment.log" 2>&1
rc=$?
msg="roslaunch exited $rc"
if [ -f "$bag_dir/outcome.json" ] && [ -f "$bag_dir/run.bag" ]; then
  outcome=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["outcome"])' "$bag_dir/outcome.json")
  # 25 s of simulated time end in the time limit, driving: any other outcome is a failure here
  if [ "$outcome" = timeout ]; then rc=0; else rc=1; msg="outcome '$outcome' (expected timeout after 25 s)"; fi
else
  rc=1; msg="no outcome.json/run.bag in $bag_dir (roslaunch exited $rc): $(tail -n 5 "$work/lane_experiment.log" | tr '\n' ' ')"
fi
record "lane_experiment" $rc "$msg" $((SECONDS - t0))

# --- 3. analyze_bag --------------------------------------------------------------------------------
t0=$SECONDS
if [ -f "$bag_dir/run.bag" ]; then
  out=$(in_install "rosrun auriga_bringup analyze_bag '$bag_dir/run.bag' --quiet" 2>&1)
  rc=$?
  if [ $rc -eq 0 ]; then
    for f in summary.json report.md panels.png; do
      [ -s "$bag_dir/$f" ] || { rc=1; out="analyze_bag wrote no $f"; }
    done
    if [ $rc -eq 0 ] && ! /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["distance"] > 1.0' "$bag_dir/summary.json"; then
      rc=1; out="summary.json: the vehicle did not move (distance <= 1 m)"
    fi
  fi
  record "analyze_bag" $rc "$(echo "$out" | tail -n 3 | tr '\n' ' ')" $((SECONDS - t0))
else
  record "analyze_bag" 1 "no bag to analyse" 0
fi

write_junit
fails=0
for r in "${results[@]}"; do [ "$r" -ne 0 ] && fails=$((fails + 1)); done
$keep && echo "[install] kept $tmp"
echo "[install] ${#names[@]} checks, $fails failed"
[ $fails -eq 0 ]
