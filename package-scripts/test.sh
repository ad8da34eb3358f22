#!/usr/bin/env bash
# Sets up, builds (release, ASan+UBSan, fuzz) and runs every test. CI runs exactly this.
#   package-scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
package-scripts/setup.sh release asan fuzz
mkdir -p tests/artifacts
status=0
echo "== release build: every test (unit, integration, browser, checks) =="
ctest --preset release -j2 || status=1
echo "== ASan+UBSan build: unit and non-browser integration tests =="
ctest --preset asan -j2 -LE "browser|check" || status=1
echo "== libFuzzer targets: 20 s each from the seeds in tests/fuzz =="
ctest --preset fuzz -j2 || status=1
echo "test.sh: finished in $(( $(date +%s) - start )) s, status $status"
exit $status
