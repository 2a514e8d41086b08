#!/usr/bin/env bash
# Restricts ROS 1 traffic of this computer to one network interface (and loopback).
#   rosrun auriga_bringup ros_firewall.sh apply IFACE [MASTER_PORT]    (root; nftables table inet adas_ros)
#   rosrun auriga_bringup ros_firewall.sh remove
#   rosrun auriga_bringup ros_firewall.sh show
# ROS 1 binds the master, every node's XML-RPC server and every TCPROS/UDPROS port on all
# addresses (INADDR_ANY), whatever ROS_IP says; the nodes' ports are ephemeral. This table drops
# new inbound connections to the master port and to the ephemeral port range arriving on any other
# interface, so the stack is reachable through the configured link only. Outgoing traffic and
# replies are untouched; other services on fixed ports below the ephemeral range are unaffected.
set -euo pipefail

TABLE=adas_ros
cmd="${1:-}"
case "$cmd" in
  apply)
    iface="${2:?usage: ros_firewall.sh apply IFACE [MASTER_PORT]}"
    port="${3:-11311}"
    if ! ip link show dev "$iface" >/dev/null 2>&1; then
      echo "ros_firewall: no network interface '$iface' here (ip link show)" >&2
      exit 2
    fi
    read -r lo hi < /proc/sys/net/ipv4/ip_local_port_range
    nft delete table inet "$TABLE" 2>/dev/null || true
    nft -f - <<NFT
table inet $TABLE {
  chain input {
    type filter hook input priority filter; policy accept;
    iifname "lo" accept
    iifname "$iface" accept
    ct state established,related accept
    tcp dport { $port, $lo-$hi } counter drop comment "ROS master and node ports: $iface only"
    udp dport $lo-$hi counter drop comment "UDPROS: $iface only"
  }
}
NFT
    echo "ros_firewall: ROS ports ($port, $lo-$hi) reachable on lo and $iface only"
    ;;
  remove)
    nft delete table inet "$TABLE" 2>/dev/null && echo "ros_firewall: removed" || echo "ros_firewall: not applied"
    ;;
  show)
    nft list table inet "$TABLE"
    ;;
  *)
    echo "usage: ros_firewall.sh apply IFACE [MASTER_PORT] | remove | show" >&2
    exit 2
    ;;
esac
