#!/usr/bin/env bash
# Runs Scorpion's topside Janus (docs/scale-out.md): renders the config templates beside this
# script into a folder and starts Debian's janus on it, in the foreground.
#   package-scripts/janus/janus-topside.sh --interface eth0 [--http-ip 0.0.0.0] [--http-port 8088]
#       [--rtp-ports 20000-40000] [--config-dir /run/scorpion-janus] [--admin-key KEY]
#       [-- extra janus options]
# --interface is the network interface the consoles reach the topside on (ICE candidates are
# gathered only there; Janus offers no loopback candidates). Needs `apt-get install janus`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
iface="" http_ip="0.0.0.0" http_port=8088 rtp_ports="20000-40000"
config_dir="${RUNTIME_DIRECTORY:-/run/scorpion-janus}" admin_key=""
while [ $# -gt 0 ]; do
  case "$1" in
    --interface) iface="$2"; shift 2 ;;
    --http-ip) http_ip="$2"; shift 2 ;;
    --http-port) http_port="$2"; shift 2 ;;
    --rtp-ports) rtp_ports="$2"; shift 2 ;;
    --config-dir) config_dir="$2"; shift 2 ;;
    --admin-key) admin_key="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "janus-topside: unknown option '$1' (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
if [ -z "$iface" ]; then
  echo "janus-topside: --interface is required: the interface the consoles reach this machine on" \
       "(ip -br addr lists them)" >&2
  exit 2
fi
command -v janus >/dev/null || { echo "janus-topside: janus is not installed; apt-get install janus" >&2; exit 2; }
# Janus finds its own address by routing towards the internet; a tether has no such route, so
# it is told the interface's address (else it says 127.0.0.1 in its SDP).
local_ip="$(ip -4 -o addr show dev "$iface" 2>/dev/null | awk '{print $4}' | cut -d/ -f1 | head -1)"
if [ -z "$local_ip" ]; then
  echo "janus-topside: interface '$iface' has no IPv4 address (ip -br addr lists them)" >&2
  exit 2
fi
mkdir -p "$config_dir"
key_line=""
[ -n "$admin_key" ] && key_line="admin_key = \"$admin_key\""
render() {
  sed -e "s|@CONFIG_DIR@|$config_dir|g" -e "s|@ICE_INTERFACE@|$iface|g" \
      -e "s|@RTP_PORT_RANGE@|$rtp_ports|g" -e "s|@HTTP_IP@|$http_ip|g" \
      -e "s|@HTTP_PORT@|$http_port|g" -e "s|@ADMIN_KEY_LINE@|$key_line|g" "$here/$1.in" \
      > "$config_dir/$1"
}
render janus.jcfg
render janus.transport.http.jcfg
render janus.plugin.streaming.jcfg
exec janus -F "$config_dir" -C "$config_dir/janus.jcfg" -i "$local_ip" -o "$@"
