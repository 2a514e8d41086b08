#!/usr/bin/env bash
# Starts one side of the two-computer split (paper Figure 4) with the network settings of
# config/network/link.yaml: ROS_MASTER_URI = the vehicle computer's address, ROS_IP = this
# computer's address (checked to be one of its own).
#   scripts/two_computers.sh vehicle   [--link FILE] [--firewall] [roslaunch args...]
#   scripts/two_computers.sh interface [--link FILE] [roslaunch args...]
#   scripts/two_computers.sh env vehicle|interface [--link FILE]   (prints the exports)
# vehicle:   runs the master + adas_haptics/vehicle_computer.launch; --firewall (root) limits ROS
#            traffic to the link interface (scripts/ros_firewall.sh).
# interface: waits for the vehicle's master, then adas_haptics/interface_pc.launch.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(dirname "$here")"
export PATH=/usr/bin:$PATH

print_only=false
if [ "${1:-}" = env ]; then print_only=true; shift; fi
role="${1:-}"
shift || true
case "$role" in vehicle|interface) ;; *)
  echo "usage: two_computers.sh [env] vehicle|interface [--link FILE] [--firewall] [roslaunch args...]" >&2
  exit 2 ;;
esac

link="$repo/config/network/link.yaml"
firewall=false
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --link) link="$2"; shift 2 ;;
    --firewall) firewall=true; shift ;;
    *) args+=("$1"); shift ;;
  esac
done

# vehicle address, vehicle interface, interface-PC address, master port
read -r v_addr v_iface i_addr port < <(/usr/bin/python3 - "$link" <<'PY'
import sys, ipaddress, yaml
path = sys.argv[1]
try:
    with open(path) as f:
        y = yaml.safe_load(f)
    v, i = y["vehicle_computer"], y["interface_pc"]
    for who, addr in (("vehicle_computer.address", v["address"]), ("interface_pc.address", i["address"])):
        ipaddress.ip_address(str(addr))
    port = int(y.get("master_port", 11311))
    if not 1 <= port <= 65535:
        raise ValueError("master_port %d not in 1..65535" % port)
    print(v["address"], v["interface"], i["address"], port)
except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError) as e:
    sys.stderr.write("two_computers: %s: %s\n" % (path, e))
    sys.exit(2)
PY
)

if [ "$role" = vehicle ]; then my_addr="$v_addr"; else my_addr="$i_addr"; fi
export ROS_MASTER_URI="http://$v_addr:$port"
export ROS_IP="$my_addr"
unset ROS_HOSTNAME
if $print_only; then
  echo "export ROS_MASTER_URI=$ROS_MASTER_URI"
  echo "export ROS_IP=$ROS_IP"
  exit 0
fi

if ! ip -o addr show | awk '{print $4}' | cut -d/ -f1 | grep -qx "$my_addr"; then
  echo "two_computers: $my_addr ($role address in $link) is not an address of this computer" >&2
  ip -o addr show | awk '{print "  " $2 ": " $4}' >&2
  exit 2
fi

if ! rospack find adas_haptics >/dev/null 2>&1; then
  # shellcheck disable=SC1091
  source "$repo/catkin_ws/devel/setup.bash"
fi
echo "two_computers: $role, ROS_MASTER_URI=$ROS_MASTER_URI ROS_IP=$ROS_IP"

if [ "$role" = vehicle ]; then
  if $firewall; then bash "$here/ros_firewall.sh" apply "$v_iface" "$port"; fi
  exec roslaunch -p "$port" adas_haptics vehicle_computer.launch "${args[@]}"
else
  echo "two_computers: waiting for the vehicle computer's master at $ROS_MASTER_URI"
  exec roslaunch --wait adas_haptics interface_pc.launch "${args[@]}"
fi
