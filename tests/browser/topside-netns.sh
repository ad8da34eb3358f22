#!/usr/bin/env bash
# Runs tests/browser/topside.test.mjs against a real Janus (Debian's janus) on a veth pair in a
# network namespace made here: Janus offers no loopback ICE candidates, so the console and
# Janus must meet on a real interface. The namespace, the veth pair and Janus go whatever
# happens (trap). Skips (exit 77) only where namespaces cannot be made (not root).
#   SCORPIOND=build/release/server/scorpiond tests/browser/topside-netns.sh [script.mjs [args]]
# With a script it runs that instead (tests/bench/server/janus/viewers.mjs), with JANUS_URL and
# JANUS_PID set.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
id=$$
ns="scorpion-topside-$id"
host_if="sctop${id}h"
ns_if="sctop${id}n"
# A /30 per run from the process id, so two runs at once never share addresses.
octet=$(( (id % 60) * 4 ))
host_ip="10.231.$(( id / 60 % 250 )).$(( octet + 1 ))"
ns_ip="10.231.$(( id / 60 % 250 )).$(( octet + 2 ))"
janus_dir="$(mktemp -d)"
janus_pid=""

cleanup() {
  [ -n "$janus_pid" ] && kill "$janus_pid" 2>/dev/null && wait "$janus_pid" 2>/dev/null
  ip link del "$host_if" 2>/dev/null
  ip netns del "$ns" 2>/dev/null
  rm -rf "$janus_dir"
}
trap cleanup EXIT INT TERM

if [ "$(id -u)" != 0 ]; then
  echo "SKIP: the topside Janus test makes a network namespace and a veth pair, which needs root" \
       "(run as root or with sudo; CI runs as root)"
  exit 77
fi
command -v janus >/dev/null || { echo "FAIL: janus is not installed (package-scripts/setup.sh installs it)"; exit 1; }
[ -f /usr/share/javascript/janus-gateway/janus.js ] || { echo "FAIL: libjs-janus-gateway is not installed"; exit 1; }
if ! ip netns add "$ns" 2>"$janus_dir/err"; then
  echo "SKIP: cannot make a network namespace here: $(cat "$janus_dir/err")"
  exit 77
fi
set -e
ip link add "$host_if" type veth peer name "$ns_if"
ip link set "$ns_if" netns "$ns"
ip addr add "$host_ip/30" dev "$host_if"
ip link set "$host_if" up
ip netns exec "$ns" ip addr add "$ns_ip/30" dev "$ns_if"
ip netns exec "$ns" ip link set "$ns_if" up
ip netns exec "$ns" ip link set lo up
set +e

ip netns exec "$ns" "$repo/package-scripts/janus/janus-topside.sh" --interface "$ns_if" \
  --http-ip "$ns_ip" --config-dir "$janus_dir" --rtp-ports 30000-30999 -- -d 3 \
  >"$janus_dir/janus.log" 2>&1 &
janus_pid=$!
url="http://$ns_ip:8088/janus"
for _ in $(seq 1 100); do
  curl -s -m 1 -X POST "$url" -d '{"janus":"ping","transaction":"p"}' | grep -q pong && break
  sleep 0.1
done
if ! curl -s -m 1 -X POST "$url" -d '{"janus":"ping","transaction":"p"}' | grep -q pong; then
  echo "FAIL: Janus did not answer at $url; its log:"; cat "$janus_dir/janus.log"; exit 1
fi
[ -n "${SCORPION_ARTIFACTS:-}" ] && mkdir -p "$SCORPION_ARTIFACTS/topside"
if [ $# -gt 0 ]; then
  JANUS_URL="$url" JANUS_PID="$janus_pid" node "$@"
else
  JANUS_URL="$url" JANUS_PID="$janus_pid" node --test "$here/topside.test.mjs"
fi
rc=$?
[ $rc -ne 0 ] && { echo "--- Janus's log:"; tail -40 "$janus_dir/janus.log"; }
exit $rc
