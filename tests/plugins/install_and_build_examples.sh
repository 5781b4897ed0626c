#!/usr/bin/env bash
# Installs starling into a temporary prefix, moves the prefix (the package must be
# relocatable), builds examples/plugin-template, examples/grey-wolf and examples/cost-term-plugin out of tree against it
# and runs their tests; then checks the three ways of naming a plugin.
#   install_and_build_examples.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build="$1"; source="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"

cmake --install "$build" --prefix "$work/prefix-first" >/dev/null
mv "$work/prefix-first" "$work/prefix"   # relocated after installation
prefix="$work/prefix"
starling="$prefix/bin/starling"

for example in plugin-template grey-wolf cost-term-plugin; do
  echo "== $example =="
  cmake -S "$source/examples/$example" -B "$work/$example" -G Ninja \
        -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  cmake --build "$work/$example"
  ctest --test-dir "$work/$example" --output-on-failure
done

echo "== STARLING_PLUGIN_PATH =="
# (Outputs go to files before grep: `grep -q` in a pipe would close it early, and the writer's
# SIGPIPE fails the pipeline under pipefail.)
STARLING_PLUGIN_PATH="$work/grey-wolf" "$starling" list algorithms >"$work/list.txt"
grep -q '^  gwo ' "$work/list.txt"

echo "== manifests: listed without being opened, opened when used =="
# The installed pagmo plugin got a manifest of its own (installing rewrote its RPATH), and the
# grey-wolf example asks for one: `list` names their components without opening either.
test -f "$prefix/lib/starling/plugins/libstarling_pagmo.manifest.json"
test -f "$work/grey-wolf/libgrey_wolf.manifest.json"
LD_DEBUG=files STARLING_PLUGIN_PATH="$work/grey-wolf" "$starling" list algorithms \
  >"$work/list-lazy.txt" 2>"$work/list-lazy.err"
grep -q '^  gwo ' "$work/list-lazy.txt"
grep -q '^  pagmo-de ' "$work/list-lazy.txt"
if grep -E 'calling init: .*(libgrey_wolf|libstarling_pagmo)\.so' "$work/list-lazy.err"; then
  echo "a plugin with a manifest was opened by list"; exit 1
fi
grep -q 'calling init: .*libstarling_path_planning_plugin\.so' "$work/list-lazy.err"

echo "== plugins: in an experiment file =="
cat > "$work/with-plugin.yaml" <<YAML
plugins: [grey-wolf/libgrey_wolf.so]
runs: 2
termination: {evaluations: 2000}
problems: [{name: sphere, dimension: 4}]
algorithms: [{name: gwo, population: 20}, {name: spso, population: 20}]
YAML
"$starling" run "$work/with-plugin.yaml" --threads 1 --out "$work/with-plugin-results" >"$work/run.txt"
grep -q gwo "$work/run.txt"
"$starling" stats "$work/with-plugin-results" --reference spso >"$work/stats.txt"
grep -q gwo "$work/stats.txt"

echo "== a broken plugin is an error naming the file, and list still works =="
if "$starling" --plugin "$work/nonexistent.so" run "$work/with-plugin.yaml" 2>"$work/err.txt"; then
  echo "expected a failure"; exit 1
fi
grep -q "nonexistent.so" "$work/err.txt"
"$starling" --plugin "$work/nonexistent.so" list algorithms >"$work/list2.txt" 2>/dev/null
grep -q spso "$work/list2.txt"
echo "all plugin checks passed"
