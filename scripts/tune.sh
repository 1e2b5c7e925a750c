#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default job. Until the tuner lands
# (issue 5) the default job is the hover-with-noise scenario flown with the hand-picked
# gains, LADRC and the PID baseline side by side.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$LADRC_ROOT/scripts/deps.sh"

ladrc_install_missing
BUILD_DIR="${LADRC_BUILD_DIR:-$LADRC_ROOT/build}"
ladrc_build "$BUILD_DIR" >/dev/null
CLI="$BUILD_DIR/bin/ladrc-tune"
OUT="${LADRC_OUT:-$LADRC_ROOT/out}"
mkdir -p "$OUT"
for controller in ladrc pid; do
  "$CLI" simulate "$LADRC_ROOT/configs/scenarios/paper_hover_noise.json" --controller "$controller" \
    --trace "$OUT/hover_noise_$controller.csv" --metrics "$OUT/hover_noise_$controller.json"
  echo
done
echo "Traces and metrics in $OUT"
