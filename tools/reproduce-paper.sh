#!/bin/sh
# Regenerates the paper's tables 1-3 (Phung & Ha 2021) twice: in the paper's units (the public
# code's cost, configs/experiments/paper-table{1,2,3}.yaml) and in the safe mode's metres
# (paper-table{1,2,3}-safe.yaml). Prints each table in the paper's layout (Markdown and LaTeX)
# and makes the report when `starling report` is available.
#
#   tools/reproduce-paper.sh [OUT] [THREADS]
#
# OUT defaults to results/paper, THREADS to all cores. STARLING may name the executable
# (default: build/release/bin/starling, else `starling` on the PATH). Interrupted? Run the same
# command again: every experiment continues with --resume and redoes only unfinished runs.
# Time and machine go to OUT/timing.md for docs/reproduction.md.
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-results/paper}
threads=${2:-0}
if [ -z "${STARLING:-}" ]; then
    if [ -x "$here/build/release/bin/starling" ]; then STARLING="$here/build/release/bin/starling"
    else STARLING=starling; fi
fi
mkdir -p "$out"
timing="$out/timing.md"
{
    echo "# Reproduction of tables 1-3"
    echo
    echo "- starling: $("$STARLING" --version)"
    echo "- machine: $(uname -srm), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //')"
    echo "- threads: ${threads} (0 = all cores)"
    echo "- started: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo
} > "$timing"

tables="1 2 3 1-safe 2-safe 3-safe"
# The statistics of a table are made in the background while the next table runs: the runs
# are the long part, and they need not wait for the tables of the one before.
statistics() {
    dir="$out/table$1"
    case "$1" in
        *-safe) units="safe mode, metres" ;;
        *) units="the paper's units" ;;
    esac
    "$STARLING" stats "$dir" --table paper --decimals 0 > "$out/table$1.md"
    "$STARLING" stats "$dir" --table paper --decimals 0 --format latex \
        --caption "Fitness values, table ${1%-safe} of Phung and Ha (2021), reproduced ($units)" \
        > "$out/table$1.tex"
    "$STARLING" stats "$dir" > "$out/table$1-statistics.md"
}
pids=""
for table in $tables; do
    start=$(date +%s)
    "$STARLING" run "$here/configs/experiments/paper-table$table.yaml" --out "$out/table$table" \
        --threads "$threads" --resume
    end=$(date +%s)
    echo "- table $table: $((end - start)) s this session (runs done earlier in $out/table$table not counted)" >> "$timing"
    statistics "$table" &
    pids="$pids $!"
done
status=0
for pid in $pids; do wait "$pid" || status=1; done
[ "$status" -eq 0 ] || { echo "reproduce-paper: starling stats failed (see above)" >&2; exit 1; }
echo "- tables ready: $(date -u +%Y-%m-%dT%H:%M:%SZ)" >> "$timing"
for table in $tables; do
    case "$table" in
        *-safe) units="safe mode, metres" ;;
        *) units="the paper's units" ;;
    esac
    echo
    echo "== table $table ($units, $out/table$table) =="
    cat "$out/table$table.md"
done

if "$STARLING" report --help > /dev/null 2>&1; then
    for table in $tables; do "$STARLING" report "$out/table$table" --quiet || true; done
fi
echo "- finished (reports included): $(date -u +%Y-%m-%dT%H:%M:%SZ)" >> "$timing"
echo
echo "tables: $out/table{1,2,3}{,-safe}.md and .tex; full statistics: $out/table*-statistics.md;"
echo "timing: $timing"
