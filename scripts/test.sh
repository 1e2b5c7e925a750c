#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite; then the consumer check and
# the hardening stage (the suite under ASan+UBSan and short fuzz runs, docs/hardening.md).
# CI runs all of it (.ci/run). LADRC_SANITIZE=0 skips the hardening stage for a quicker
# local run.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$LADRC_ROOT/scripts/deps.sh"

SANITIZE="${LADRC_SANITIZE:-1}"
if [ "$SANITIZE" != 0 ]; then
  ladrc_install_missing "${LADRC_SANITIZE_PACKAGES[@]}"
else
  ladrc_install_missing
fi
BUILD_DIR="${LADRC_BUILD_DIR:-$LADRC_ROOT/build}"
start=$SECONDS
bash "$LADRC_ROOT/scripts/format_check.sh"  # every C++ file as .clang-format lays it out
ladrc_build "$BUILD_DIR"
(cd "$BUILD_DIR" && ctest --output-on-failure -j"$(nproc)" --timeout 600)
bash "$LADRC_ROOT/scripts/consumer_check.sh" "$BUILD_DIR"  # installed package + fresh gains.hpp + examples/consumer (docs/integration.md)
# Mutated shipped configs through every subcommand: exit 2, file and field named, nothing
# written (docs/hardening.md). Every 4th mutation of each file and kind; without --sample, all.
python3 "$LADRC_ROOT/scripts/mutation_check.py" --tool "$BUILD_DIR/bin/ladrc-tune" --sample 4 | tail -1
echo "== test.sh: build, suite, consumer and mutation checks took $((SECONDS - start)) s" >&2
# The same tool built without MPI still tunes, and refuses to run as one of several ranks:
# with the hardening stage, on its build (clang, without MPI and pagmo2); otherwise on a g++
# build of the tool alone.
if [ "$SANITIZE" != 0 ]; then
  bash "$LADRC_ROOT/scripts/sanitize.sh"
  bash "$LADRC_ROOT/scripts/no_mpi_check.sh" "${LADRC_SAN_DIR:-$LADRC_ROOT/build-san}"
else
  bash "$LADRC_ROOT/scripts/no_mpi_check.sh" "$BUILD_DIR-nompi"
  echo "== test.sh: LADRC_SANITIZE=0: ASan/UBSan suite and fuzz runs skipped (CI runs them)" >&2
fi
echo "== test.sh: everything took $((SECONDS - start)) s" >&2
