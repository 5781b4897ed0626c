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
# intercept_tls_get_addr=0: the sanitizer runtime of GCC 12 (and LLVM up to 16) mistakes a
# dynamic TLS block that happens to start 16 bytes past a page for glibc 2.19's layout, and its
# leak checker then dies at exit ("Tracer caught signal 11", google/sanitizers#1322); it struck
# `starling run --check` of faithful-spso.yaml every time. Leaks are still checked.
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
  ctest --preset sanitize -j "$jobs"
