#!/usr/bin/env bash
# The README's main command. On a fresh Debian 12 machine it installs the Debian packages
# starling needs (tools/install-deps.sh), builds the optimised preset, runs the quick experiment
# (SPSO against PSO on the built-in synthetic scenario), prints one summary table (`starling run`)
# and the paired tests against SPSO (`starling stats --table tests`), writes the report (it opens
# on the interactive 3D view of the paths), and ends with one line: where the report is.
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
echo "### Paired tests against spso"
echo
"$starling" stats "$out" --reference spso --table tests
# The report's own progress lines are left out (--quiet); its warnings still reach stderr.
"$starling" report "$out" --quiet >/dev/null
echo "report: $(cd "$out" && pwd)/report/index.html"
