#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$LADRC_ROOT/scripts/deps.sh"

ladrc_install_missing
BUILD_DIR="${LADRC_BUILD_DIR:-$LADRC_ROOT/build}"
ladrc_build "$BUILD_DIR"
cd "$BUILD_DIR"
ctest --output-on-failure -j"$(nproc)" --timeout 600
# The same tool built without MPI still tunes, and refuses to run as one of several ranks.
bash "$LADRC_ROOT/scripts/no_mpi_check.sh" "$BUILD_DIR-nompi"
# The ASan/UBSan suite and short fuzz runs (docs/hardening.md); not yet part of CI: see docs/hardening.md.
if [ "${LADRC_SANITIZE:-0}" = 1 ]; then bash "$LADRC_ROOT/scripts/sanitize.sh"; fi
bash "$LADRC_ROOT/scripts/consumer_check.sh" "$BUILD_DIR"  # installed package + fresh gains.hpp + examples/consumer (docs/integration.md)
