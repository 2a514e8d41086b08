#!/usr/bin/env bash
# Wheel reading -> /cmd_vel latency through the ADAS transform (wall time), in one run: the chain
# as nodelets in one manager, then as separate processes; medians, p99 and their ratio.
set -euo pipefail
export PATH=/usr/bin:$PATH
out=$(mktemp -d)
for mode in nodelet process; do
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  ROS_MASTER_URI=http://127.0.0.1:$port timeout 120 roslaunch -p "$port" adas_haptics bench_latency.launch \
    mode:=$mode out_file:="$out/$mode.txt" > "$out/$mode.log" 2>&1 || true
  [ -s "$out/$mode.txt" ] || { echo "bench_latency: $mode run gave no result (log: $out/$mode.log)" >&2; exit 1; }
done
read -r nm np nn < "$out/nodelet.txt"
read -r pm pp pn < "$out/process.txt"
printf 'wheel reading -> /cmd_vel (includes the ADAS 10 ms cycle), %s samples each:\n' "$nn"
printf '  nodelets in one manager : median %7.3f ms   p99 %7.3f ms\n' "$nm" "$np"
printf '  separate processes      : median %7.3f ms   p99 %7.3f ms\n' "$pm" "$pp"
/usr/bin/python3 -c "print('  ratio process/nodelet   : median %.2f, p99 %.2f' % ($pm / $nm, $pp / $np))"
rm -rf "$out"
