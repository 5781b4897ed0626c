#!/usr/bin/env bash
# The README's main command. On a fresh Debian 12 machine it installs the Debian packages
# starling needs (tools/install-deps.sh), builds the optimised preset, runs the quick experiment
# (SPSO against PSO on the built-in synthetic scenario), prints the statistics table and writes
# the report, then prints where the report is.
#
#   bash tools/quickstart.sh [RESULTS_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target starling

starling="$root/build/release/bin/starling"
out="${1:-results/quick-$(date +%Y%m%d-%H%M%S)}"
"$starling" run configs/experiments/quick.yaml --out "$out"
echo
"$starling" stats "$out" --reference spso
echo
"$starling" report "$out"
echo
echo "report: $(cd "$out" && pwd)/report/index.html"
