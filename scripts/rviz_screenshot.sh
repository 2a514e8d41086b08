#!/usr/bin/env bash
# Renders an RViz layout offscreen and saves a PNG, for machines with no display.
#   scripts/rviz_screenshot.sh CONFIG.rviz OUT.png [SECONDS]
# Needs a running ROS master (roscore, or the simulator's launch file) that publishes what the
# layout shows. Starts Xvfb on a free display (1280x800x24), runs RViz there with Mesa's software
# OpenGL (LIBGL_ALWAYS_SOFTWARE=1), waits SECONDS (default 10) for the displays to fill, grabs the
# screen with ImageMagick's `import -window root`, and stops everything it started, also on error
# or Ctrl-C. RViz's own output goes to OUT.png.rviz.log; its ERROR lines are repeated here.
# Exit codes: 0 saved, 1 failure (message says why), 2 usage.
set -euo pipefail

usage() {
  echo "usage: $0 CONFIG.rviz OUT.png [SECONDS]" >&2
  exit 2
}
[ $# -ge 2 ] && [ $# -le 3 ] || usage
config=$1
out=$2
wait_s=${3:-10}
die() {
  echo "rviz_screenshot: $*" >&2
  exit 1
}

# Debian's ROS needs Debian's python3 first on PATH (see ../shared/reference/platform.md).
export PATH=/usr/bin:$PATH
[[ "$wait_s" =~ ^[0-9]+([.][0-9]+)?$ ]] || die "SECONDS '$wait_s' is not a positive number"
[ -f "$config" ] || die "no RViz config '$config'"
out_dir=$(dirname -- "$out")
[ -d "$out_dir" ] || die "output directory '$out_dir' does not exist"
for tool in Xvfb rviz import rostopic; do
  command -v "$tool" >/dev/null 2>&1 || die "'$tool' not found (run scripts/install_deps.sh)"
done
if ! timeout 10 rostopic list >/dev/null 2>&1; then
  die "no ROS master at ${ROS_MASTER_URI:-http://localhost:11311} (start roscore or the simulator first)"
fi

xvfb_pid=""
rviz_pid=""
log="$out.rviz.log"
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  # Stop only what this script started, by pid (RViz runs in its own process group).
  if [ -n "$rviz_pid" ] && kill -0 "$rviz_pid" 2>/dev/null; then
    kill -TERM -- "-$rviz_pid" 2>/dev/null || kill -TERM "$rviz_pid" 2>/dev/null || true
    for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$rviz_pid" 2>/dev/null || break; sleep 0.3; done
    kill -KILL -- "-$rviz_pid" 2>/dev/null || true
  fi
  if [ -n "$xvfb_pid" ] && kill -0 "$xvfb_pid" 2>/dev/null; then
    kill -TERM "$xvfb_pid" 2>/dev/null || true
    for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$xvfb_pid" 2>/dev/null || break; sleep 0.3; done
    kill -KILL "$xvfb_pid" 2>/dev/null || true
  fi
  wait 2>/dev/null || true
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# A free display: no lock file and no socket.
display=""
for n in $(seq 99 199); do
  if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then
    display=$n
    break
  fi
done
[ -n "$display" ] || die "no free X display in :99..:199"

Xvfb ":$display" -screen 0 1280x800x24 -nolisten tcp >"$out.xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 1 50); do
  [ -e "/tmp/.X11-unix/X$display" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || die "Xvfb :$display exited: $(tail -n 3 "$out.xvfb.log")"
  sleep 0.1
done
[ -e "/tmp/.X11-unix/X$display" ] || die "Xvfb :$display did not start within 5 s"
rm -f "$out.xvfb.log"

DISPLAY=":$display" LIBGL_ALWAYS_SOFTWARE=1 setsid rviz -d "$config" >"$log" 2>&1 &
rviz_pid=$!
# Wait, but fail early if RViz dies.
end=$(awk -v s="$wait_s" 'BEGIN { print s * 10 }')
for _ in $(seq 1 "${end%.*}"); do
  kill -0 "$rviz_pid" 2>/dev/null || die "rviz exited early; its log ($log):
$(tail -n 20 "$log")"
  sleep 0.1
done

rm -f "$out"
import -display ":$display" -window root "$out" || die "import could not grab display :$display"
[ -s "$out" ] || die "import wrote nothing to '$out'"
# An all-one-colour screenshot means RViz drew nothing.
if command -v identify >/dev/null 2>&1; then
  sd=$(identify -format '%[fx:standard_deviation]' "$out" 2>/dev/null || echo 1)
  awk -v s="$sd" 'BEGIN { exit !(s < 0.001) }' && die "'$out' is a uniform image: RViz drew nothing"
fi
errors=$(grep -E '\[ *ERROR' "$log" || true)
if [ -n "$errors" ]; then
  echo "rviz_screenshot: RViz reported errors (full log $log):" >&2
  echo "$errors" >&2
fi
echo "rviz_screenshot: saved $out ($(identify -format '%wx%h' "$out" 2>/dev/null || echo '?'))"
