#!/usr/bin/env bash
# Sets up, builds and starts scorpiond with the built-in simulator; open the printed URL.
#   package-scripts/run.sh [scorpiond options, e.g. --listen 0.0.0.0 --port 8080]
set -euo pipefail
cd "$(dirname "$0")/.."
package-scripts/setup.sh release
exec build/release/server/scorpiond "$@"
