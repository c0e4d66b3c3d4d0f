#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (the CMake
# workflow preset "sanitize", build/sanitize): installs the Debian packages first, then runs
# configure, build and ctest, the ctest run inside one xvfb-run as scripts/test.sh does. A
# sanitizer finding stops the test that made it (halt_on_error, abort_on_error).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

bash scripts/install-deps.sh

if [ -z "${M44_UNDER_XVFB:-}" ]; then
    export M44_UNDER_XVFB=1
    exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" "$@"
fi

cmake --workflow --preset sanitize
