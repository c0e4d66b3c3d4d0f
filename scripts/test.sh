#!/usr/bin/env bash
# Builds the project and runs every test: installs the Debian packages first (skipping what is
# present), then runs a CMake workflow preset (configure, build, ctest): "ci" by default, or the
# one named (scripts/test-sanitize.sh gives "sanitize"). The whole ctest run happens inside one
# xvfb-run, so that window tests open a real (virtual) display.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
preset=${1:-ci}

bash scripts/install-deps.sh

if [ -z "${M44_UNDER_XVFB:-}" ]; then
    export M44_UNDER_XVFB=1
    exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" "$@"
fi

cmake --workflow --preset "$preset"
