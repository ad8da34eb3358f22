#!/usr/bin/env bash
# Installs what Scorpion needs on Debian 12 (only what is missing), the npm packages from the
# committed lock files, and builds with ccache. Idempotent: a second run installs nothing.
#   package-scripts/setup.sh [release|asan ...]   (default: release)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("${@:-release}")

# Build, run and test dependencies, all from Debian.
packages=(
  cmake ninja-build g++ ccache pkg-config git
  libboost1.81-dev nlohmann-json3-dev libeigen3-dev libgtest-dev libgmock-dev
  clang-format curl ca-certificates
  chromium
  libopencv-dev libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev libnice-dev
  libgstreamer-plugins-bad1.0-dev gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  gstreamer1.0-plugins-bad gstreamer1.0-plugins-ugly gstreamer1.0-nice gstreamer1.0-libav
  gstreamer1.0-tools gstreamer1.0-libcamera ffmpeg iproute2
  python3-numpy python3-decorator liblbfgsb0 python3-onnx
  libsodium-dev clang-14 libfuzzer-14-dev
)
# docs/scripting.md's walk-through (and its test) reads the answers with jq.
packages+=(jq)
# The topside Janus (docs/scale-out.md): janus for its test, janus.js that scorpiond serves.
packages+=(janus libjs-janus-gateway)
# The manipulators' GPIO enables (libgpiod) on the Pi and in the build everywhere.
packages+=(libgpiod-dev)
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" = 0 ] || SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# scipy is only for the independent allocation check. Debian's python3-scipy depends (through
# pythran) on libboost1.74-dev, which conflicts with libboost1.81-dev, so its package is
# unpacked into a folder of its own instead of installed; numpy comes from Debian as usual.
scipy_dir=/opt/scorpion-scipy
if [ ! -d "$scipy_dir/usr/lib/python3/dist-packages/scipy" ]; then
  echo "setup: unpacking Debian's python3-scipy into $scipy_dir"
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get download python3-scipy >/dev/null)
  $SUDO mkdir -p "$scipy_dir"
  $SUDO dpkg-deb -x "$tmp"/python3-scipy_*.deb "$scipy_dir"
  rm -rf "$tmp"
fi

# npm packages for the tests (playwright-core drives Debian's Chromium; no browser download).
if [ ! -d tests/node_modules ] || [ tests/package-lock.json -nt tests/node_modules/.package-lock.json ]; then
  (cd tests && npm ci --no-audit --no-fund)
fi
# The console's own npm package: three.js for the photosphere viewer (served at /vendor/three/).
if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  (cd web && npm ci --no-audit --no-fund)
fi

export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# Paths relative to the checkout, so a fresh clone elsewhere still hits the cache.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
for preset in "${presets[@]}"; do
  [ -f "build/$preset/build.ninja" ] || cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
done
