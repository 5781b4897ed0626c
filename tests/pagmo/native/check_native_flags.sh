#!/usr/bin/env bash
# The `native` preset (-march=native) against Debian's libpagmo, without building the preset:
#   1. a program with the preset's CMAKE_CXX_FLAGS that makes and destroys a pagmo cmaes and
#      evolves with it runs to the end (before the preset pinned Eigen's heap allocation, this
#      crashed in cmaes's destructor);
#   2. isa_guard.hpp refuses -mavx with only the alignment pinned (the combination that crashed)
#      and accepts the preset's flags and the default ones.
#   check_native_flags.sh CXX SOURCE_DIR WORK_DIR
set -euo pipefail
cxx="$1"; source="$2"; work="$3"
mkdir -p "$work"
here="$source/tests/pagmo/native"
flags="$(/usr/bin/python3 -c '
import json, sys
presets = json.load(open(sys.argv[1]))["configurePresets"]
print(next(p for p in presets if p["name"] == "native")["cacheVariables"]["CMAKE_CXX_FLAGS"])
' "$source/CMakePresets.json")"
includes=(-I"$source/plugins/pagmo/include" -I/usr/include/eigen3)
echo "native preset flags: $flags"

# shellcheck disable=SC2086  # the flags are words
"$cxx" -std=c++20 -O1 $flags "${includes[@]}" "$here/cmaes_lifetime.cpp" -o "$work/cmaes_lifetime" \
  -lpagmo -ltbb
"$work/cmaes_lifetime"

guard() {  # guard NAME FLAGS...: compiles guard_only.cpp; prints whether it compiled
  local name="$1"; shift
  if "$cxx" -std=c++20 -fsyntax-only "$@" "${includes[@]}" "$here/guard_only.cpp" \
       2>"$work/guard-$name.log"; then echo accepted; else echo refused; fi
}
# shellcheck disable=SC2086
test "$(guard native $flags)" = accepted
test "$(guard default)" = accepted
test "$(guard avx-aligned-only -mavx -DEIGEN_MAX_ALIGN_BYTES=16)" = refused
grep -q "EIGEN_MALLOC_ALREADY_ALIGNED=1" "$work/guard-avx-aligned-only.log"
echo "the native preset's flags work with Debian's libpagmo, and the guard refuses the rest"
