#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (the CMake
# workflow preset "sanitize", build/sanitize), as scripts/test.sh runs the ordinary one: the
# packages installed first, the ctest run inside one xvfb-run. A sanitizer finding stops the
# test that made it (halt_on_error, abort_on_error).
set -euo pipefail
exec bash "$(dirname "$0")/test.sh" sanitize
