#!/usr/bin/env bash
# Fuzzes every harness of fuzz/ with libFuzzer (clang-14, ASan + UBSan) for SECONDS each
# (default 60), one after the other, under `nice -n 10`. Each harness starts from its seed
# corpus (fuzz/corpus/NAME) and its regression inputs (fuzz/regressions/NAME); new inputs go to
# build/fuzz/corpus/NAME, crashes, leaks, timeouts and out-of-memory inputs to
# build/fuzz/findings/NAME/. docs/reliability.md says how to turn a finding into a regression case.
#
#   bash tools/fuzz.sh [SECONDS] [HARNESS...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${1:-60}"
shift || true
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  harnesses=(experiment_reader scenario_reader dem_loader genotype_csv runs_jsonl mission_writers)
fi

bash tools/install-deps.sh
cmake --preset fuzz >/dev/null
nice -n 10 cmake --build --preset fuzz

# intercept_tls_get_addr=0: see tools/test.sh (a sanitizer-runtime bug with glibc >= 2.25).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0:intercept_tls_get_addr=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for name in "${harnesses[@]}"; do
  work="build/fuzz/corpus/$name"
  findings="build/fuzz/findings/$name"
  mkdir -p "$work" "$findings"
  seeds=("fuzz/corpus/$name")
  [ -d "fuzz/regressions/$name" ] && seeds+=("fuzz/regressions/$name")
  echo "== $name: $seconds s =="
  if ! nice -n 10 "build/fuzz/fuzz/fuzz_$name" "$work" "${seeds[@]}" \
      -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$findings/" -print_final_stats=1 2>"build/fuzz/$name.log"; then
    status=1
    echo "   FOUND something: $(ls "$findings" | head -3 | tr '\n' ' ') (log: build/fuzz/$name.log)"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "build/fuzz/$name.log" | sed 's/^/   /' || true
done
exit $status
