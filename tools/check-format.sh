#!/usr/bin/env bash
# Fails when a C++ file tracked by git differs from what clang-format (the repo's .clang-format)
# would write. Fix with: bash tools/check-format.sh --fix
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.cpp.in' | grep -v '\.cpp\.in$' || true)
[ ${#files[@]} -eq 0 ] && exit 0
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
if ! clang-format --dry-run --Werror "${files[@]}" 2>/tmp/starling-format.log; then
  echo "clang-format: these files need formatting (run: bash tools/check-format.sh --fix):"
  sed -n 's/^\([^: ]*\.[ch]pp\):[0-9]*:[0-9]*: .*/  \1/p' /tmp/starling-format.log | sort -u
  exit 1
fi
echo "clang-format: all files formatted"
