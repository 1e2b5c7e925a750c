#!/usr/bin/env bash
# Checks every tracked C++ file against .clang-format (issue 15). clang-format's output
# changes between major versions, so the check pins the one scripts/deps.sh installs.
# With --fix, formats the files in place instead.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$LADRC_ROOT"
format=clang-format-14
command -v "$format" >/dev/null || { echo "format_check.sh: $format not found (scripts/deps.sh installs it)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = --fix ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "format_check.sh: ${#bad[@]} file(s) differ from .clang-format (scripts/format_check.sh --fix formats them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "== format_check.sh: ${#files[@]} C++ files match .clang-format" >&2
