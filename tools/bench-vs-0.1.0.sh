#!/usr/bin/env bash
# One full SPSO run on christmas-ref at the paper's settings (500 particles x 200 iterations,
# the public code's asynchronous update), this build against 0.1.0 (commit 4db663e), side by
# side in one go: docs/performance.md. With more ALGORITHMS (qpso, theta-pso, de, ga, ...), each
# the same way: 100,500 evaluations at its default population, and in this build the death
# penalty and uniform start that 0.1.0 applied to every optimizer (it had no other rule).
#
#   bash tools/bench-vs-0.1.0.sh [REPETITIONS] [RUNS] [ALGORITHM...]   (default: spso)
#
# Each repetition times both programs, in alternating order, on two experiments: 1 run and
# 1 + RUNS runs (one thread). Their CPU-time difference over RUNS is the cost of one run without
# the start-up (loading the DEM), on a shared machine where wall time is noise. Prints the
# medians and their ratio. The 0.1.0 tree is built once, in ../old-0.1.0 (a git worktree of
# this repository, release preset); STARLING_OLD overrides where it lives, STARLING_NEW which
# starling is "this build" (bench/speed_ratios passes its own).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repetitions=${1:-5}
runs=${2:-10}
shift $(($# < 2 ? $# : 2))
algorithms=("$@")
((${#algorithms[@]})) || algorithms=(spso)
old_tree=${STARLING_OLD:-$here/../old-0.1.0}
new_bin=${STARLING_NEW:-$here/build/release/bin/starling}
old_bin=$old_tree/build/release/bin/starling
scenario=$here/configs/scenarios/christmas-ref.yaml
shared_dem=$here/../shared/data/ChrismasTerrain.tif

if [[ ! -f $shared_dem ]]; then
    echo "bench-vs-0.1.0: $shared_dem is missing (christmas-ref needs the shared DEM)" >&2
    exit 2
fi
if [[ ! -x $new_bin ]]; then
    echo "bench-vs-0.1.0: build this tree first: cmake --preset release && cmake --build --preset release" >&2
    exit 2
fi
if [[ ! -x $old_bin ]]; then
    if [[ ! -d $old_tree ]]; then
        git -C "$here" worktree add "$old_tree" 4db663e
    fi
    (cd "$old_tree" && cmake --preset release >/dev/null && cmake --build --preset release --target starling)
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
experiment() {  # name runs algorithm who(new|old)
    local setup
    if [[ $3 == spso ]]; then
        setup="{name: spso, population: 500, update: asynchronous}"
        budget="{iterations: 200}"
    else
        setup="{name: $3"
        # 0.1.0's PSO family moved the global best after the whole swarm by default; this
        # build's after each particle (the public code's): both get the public code's.
        [[ $3 == pso || $3 == theta-pso ]] && setup+=", update: asynchronous"
        [[ $4 == new ]] && setup+=", constraints: death, initialization: uniform"
        setup+="}"
        budget="{evaluations: 100500}"
    fi
    cat >"$work/$1.yaml" <<YAML
name: $1
description: $3 on christmas-ref, the paper's budget
seed: 2021
runs: $2
termination: $budget
problems:
  - {name: uav-path, label: christmas-ref, scenario: $scenario}
algorithms:
  - $setup
YAML
}

cpu_seconds() {  # binary experiment -> user + system CPU seconds of the whole process
    local out=$work/out-$RANDOM
    /usr/bin/python3 -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(r.ru_utime + r.ru_stime)' "$1" run "$work/$2.yaml" --out "$out" -j 1 -q
    rm -rf "$out"
}

median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

summary=()
for algorithm in "${algorithms[@]}"; do
    for who in new old; do
        experiment "one-$who" 1 "$algorithm" "$who"
        experiment "many-$who" $((runs + 1)) "$algorithm" "$who"
    done
    new_runs=()
    old_runs=()
    for ((r = 0; r < repetitions; ++r)); do
        for who in $( ((r % 2)) && echo "old new" || echo "new old"); do
            bin=$new_bin
            [[ $who == old ]] && bin=$old_bin
            one=$(cpu_seconds "$bin" "one-$who")
            many=$(cpu_seconds "$bin" "many-$who")
            per_run=$(awk -v a="$one" -v b="$many" -v n="$runs" 'BEGIN {printf "%.5f", (b - a) / n}')
            if [[ $who == new ]]; then new_runs+=("$per_run"); else old_runs+=("$per_run"); fi
        done
        echo "$algorithm, repetition $((r + 1)): this build ${new_runs[-1]} s, 0.1.0 ${old_runs[-1]} s CPU per run" >&2
    done
    new_median=$(median "${new_runs[@]}")
    old_median=$(median "${old_runs[@]}")
    summary+=("$(awk -v a="$algorithm" -v o="$old_median" -v n="$new_median" \
        'BEGIN {printf "  %-10s 0.1.0 %.5f  this build %.5f  speed-up %.2fx", a, o, n, o / n}')")
done
echo "one run on christmas-ref, the paper's budget (CPU seconds per run, median of $repetitions):"
printf '%s\n' "${summary[@]}"
