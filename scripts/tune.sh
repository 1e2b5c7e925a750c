#!/usr/bin/env bash
# Installs what is missing, builds, runs the default tuning job (the paper's, configs/paper.json,
# compiled into the binary) and prints its table. `scripts/tune.sh --quick` runs
# configs/quick.json instead; any other arguments go to `ladrc-tune tune`.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$LADRC_ROOT/scripts/deps.sh"

ladrc_install_missing
BUILD_DIR="${LADRC_BUILD_DIR:-$LADRC_ROOT/build}"
ladrc_build "$BUILD_DIR" >/dev/null
OUT="${LADRC_OUT:-$LADRC_ROOT/out}"
if [ "${1:-}" = "--quick" ]; then
  shift
  exec "$BUILD_DIR/bin/ladrc-tune" tune "$LADRC_ROOT/configs/quick.json" --out "$OUT" "$@"
fi
exec "$BUILD_DIR/bin/ladrc-tune" tune --out "$OUT" "$@"
