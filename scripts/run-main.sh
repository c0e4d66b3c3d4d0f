#!/usr/bin/env bash
# Builds m44 and runs the main job on its embedded default (no arguments needed). Installs the
# Debian packages first, skipping what is present. Extra arguments go to `m44 run`.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

bash scripts/install-deps.sh

cmake --preset ci >/dev/null
cmake --build --preset ci --target m44
exec ./build/ci/frontend/m44 run "$@"
