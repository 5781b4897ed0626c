#!/usr/bin/env bash
# The README's test command, and exactly what CI runs (.ci/run calls it). On a fresh Debian 12
# machine it installs the Debian packages starling needs (tools/install-deps.sh), checks the
# formatting, then builds and runs the whole test suite twice: an optimised build with warnings
# as errors, and an AddressSanitizer + UndefinedBehaviorSanitizer build.
#
#   bash tools/test.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

bash tools/install-deps.sh
bash tools/check-format.sh

jobs="$(nproc)"
echo "== optimised build (warnings are errors) =="
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j "$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build =="
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
  ctest --preset sanitize -j "$jobs"
