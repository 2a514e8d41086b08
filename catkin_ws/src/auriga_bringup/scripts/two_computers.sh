#!/usr/bin/env bash
# Starts one side of the two-computer split (paper Figure 4) with the network settings of
# auriga_bringup's config/network/link.yaml: ROS_MASTER_URI = the vehicle computer's address,
# ROS_IP = this computer's address (checked to be one of its own). Source the workspace first
# (devel/setup.bash or install/setup.bash).
#   rosrun auriga_bringup two_computers.sh vehicle   [--link FILE] [--firewall] [roslaunch args...]
#   rosrun auriga_bringup two_computers.sh interface [--link FILE] [roslaunch args...]
#   rosrun auriga_bringup two_computers.sh env vehicle|interface [--link FILE]   (prints the exports)
# vehicle:   runs the master + auriga_bringup/vehicle_computer.launch; --firewall (root) limits
#            ROS traffic to the link interface (ros_firewall.sh beside this script).
# interface: waits for the vehicle's master, then auriga_bringup/interface_pc.launch.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export PATH=/usr/bin:$PATH
if ! bringup="$(rospack find auriga_bringup 2>/dev/null)"; then
  echo "two_computers: package auriga_bringup not found: source devel/setup.bash or install/setup.bash" >&2
  exit 2
fi

print_only=false
if [ "${1:-}" = env ]; then print_only=true; shift; fi
role="${1:-}"
shift || true
case "$role" in vehicle|interface) ;; *)
  echo "usage: two_computers.sh [env] vehicle|interface [--link FILE] [--firewall] [roslaunch args...]" >&2
  exit 2 ;;
esac

link="$bringup/config/network/link.yaml"
firewall=false
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --link) link="$2"; shift 2 ;;
    --firewall) firewall=true; shift ;;
    *) args+=("$1"); shift ;;
  esac
done

# vehicle address, vehicle interface, interface-PC address, master port. A bad, missing or unknown
# field is refused naming it ('vehicle_computer.address'), before anything starts.
fields="$(/usr/bin/python3 - "$link" <<'PY'
import ipaddress, re, sys, yaml
path = sys.argv[1]
KNOWN = {"vehicle_computer": ("address", "interface"), "interface_pc": ("address",),
         "master_port": None}


def fail(msg):
    sys.stderr.write("two_computers: %s: %s\n" % (path, msg))
    sys.exit(2)


try:
    with open(path) as f:
        y = yaml.safe_load(f)
except (OSError, yaml.YAMLError) as e:
    fail(e)
if not isinstance(y, dict):
    fail("expected a mapping with %s" % ", ".join(KNOWN))
for k in y:
    if k not in KNOWN:
        fail("'%s' is not a known key (known: %s)" % (k, ", ".join(KNOWN)))


def field(section, key):
    s = y.get(section)
    if not isinstance(s, dict):
        fail("'%s' is missing or not a mapping" % section)
    for k in s:
        if k not in KNOWN[section]:
            fail("'%s.%s' is not a known key (known: %s)" % (section, k, ", ".join(KNOWN[section])))
    if key not in s:
        fail("'%s.%s' is missing" % (section, key))
    return s[key]


def address(section):
    a = field(section, "address")
    try:
        if not isinstance(a, str):
            raise ValueError
        ipaddress.ip_address(a)
    except ValueError:
        fail("'%s.address' = %r is not an IP address" % (section, a))
    return a


v_addr, i_addr = address("vehicle_computer"), address("interface_pc")
iface = field("vehicle_computer", "interface")
if not isinstance(iface, str) or not re.fullmatch(r"[A-Za-z0-9_.:@-]{1,15}", iface):
    fail("'vehicle_computer.interface' = %r is not a network interface name" % (iface,))
port = y.get("master_port", 11311)
if isinstance(port, bool) or not isinstance(port, int) or not 1 <= port <= 65535:
    fail("'master_port' = %r is not an integer in 1..65535" % (port,))
print(v_addr, iface, i_addr, port)
PY
)"
read -r v_addr v_iface i_addr port <<<"$fields"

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

echo "two_computers: $role, ROS_MASTER_URI=$ROS_MASTER_URI ROS_IP=$ROS_IP"

if [ "$role" = vehicle ]; then
  if $firewall; then bash "$here/ros_firewall.sh" apply "$v_iface" "$port"; fi
  exec roslaunch -p "$port" auriga_bringup vehicle_computer.launch "${args[@]}"
else
  echo "two_computers: waiting for the vehicle computer's master at $ROS_MASTER_URI"
  exec roslaunch --wait auriga_bringup interface_pc.launch "${args[@]}"
fi
