#!/usr/bin/env bash
# The same bits on every machine: no fused multiply-add in starling's own machine code.
# The parts compiled for AVX2 and AVX-512 (core/vector_versions.hpp) compute each lane with the
# baseline's operations only if GCC fuses no a * b + c, which it would by default in C++ where
# the target has FMA (GCC 12's avx512f clones do). CMakeLists.txt turns that off for every
# target (-ffp-contract=off); this fails if a target loses the flag. SLEEF's own library is
# not checked here: starling calls its "nofma" functions by name.
#   check_no_fused_multiply_add.sh BINARY...
set -euo pipefail
status=0
for binary in "$@"; do
    found=$(objdump -d --no-show-raw-insn "$binary" | grep -cE $'\tvfn?m(add|sub)' || true)
    if [[ $found != 0 ]]; then
        echo "$binary: $found fused multiply-add instructions, for instance:"
        objdump -d --no-show-raw-insn -C "$binary" |
            awk '/^[0-9a-f]+ <.*>:$/ {f = $0} /\tvfn?m(add|sub)/ {print "  in " f; exit}'
        status=1
    else
        echo "$binary: none"
    fi
done
exit $status
