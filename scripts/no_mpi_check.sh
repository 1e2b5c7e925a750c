#!/usr/bin/env bash
# The promise of LADRC_WITH_MPI=OFF (docs/distributed.md): without MPI the tool builds and
# tunes as before, and refuses to run as one of several ranks rather than have each rank
# run the whole job alone. Builds ladrc-tune alone into BUILD_DIR (default build-nompi),
# also without the optional pagmo2 peers, so that a build with neither is checked too.
# A BUILD_DIR already configured without MPI (scripts/test.sh passes the sanitizer build,
# which leaves MPI and pagmo2 out, rather than compile the project a third time) is used as
# it is: only ladrc-tune is brought up to date.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${1:-$LADRC_ROOT/build-nompi}"
if ! grep -qE '^LADRC_WITH_MPI:[A-Z]+=OFF$' "$BUILD_DIR/CMakeCache.txt" 2>/dev/null; then
  (cd "$LADRC_ROOT" && cmake --preset no-mpi -B "$BUILD_DIR" >/dev/null)  # CMakePresets.json
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" --target ladrc-tune >/dev/null
tool="$BUILD_DIR/bin/ladrc-tune"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

"$tool" tune "$LADRC_ROOT/configs/quick.json" --stage yaw --quiet --threads 2 --out "$out/alone"
test -s "$out/alone/gains.json"

set +e
message="$(OMPI_COMM_WORLD_RANK=1 OMPI_COMM_WORLD_SIZE=2 "$tool" tune "$LADRC_ROOT/configs/quick.json" --out "$out/rank" 2>&1)"
code=$?
set -e
if [ "$code" -ne 2 ] || ! grep -q "built without MPI" <<<"$message"; then
  echo "no_mpi_check: a build without MPI started as rank 1 of 2 should exit 2 saying so; got $code: $message" >&2
  exit 1
fi
test ! -e "$out/rank/gains.json"
echo "no_mpi_check: a build without MPI tunes alone and refuses to run as one of several ranks"
