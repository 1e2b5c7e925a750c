#!/usr/bin/env bash
# Installs the Debian packages the build needs, if any is missing. Sourced by the other
# scripts; safe to run again (it does nothing when everything is there).
set -euo pipefail

LADRC_PACKAGES=(
  cmake g++ make
  libeigen3-dev nlohmann-json3-dev libcli11-dev libnlopt-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openmpi-bin libopenmpi-dev
  gnuplot-nox
  python3
  clang-format-14
  # Optional for the build (CMake skips the pagmo: peers without it), installed so that CI
  # builds and tests them (docs/optimizer.md).
  libpagmo-dev
)

# The hardening stage (scripts/sanitize.sh): clang, its sanitizer and libFuzzer runtimes
# (a separate package), clang's OpenMP runtime, and llvm-symbolizer for readable reports.
LADRC_SANITIZE_PACKAGES=(clang libclang-rt-14-dev libomp-14-dev llvm-14)

ladrc_install_missing() {
  local missing=()
  for pkg in "${LADRC_PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "Installing missing packages: ${missing[*]}" >&2
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
}

ladrc_build() {
  local build_dir="$1"
  shift
  # The release preset of CMakePresets.json, in the folder asked for.
  (cd "$LADRC_ROOT" && cmake --preset release -B "$build_dir" "$@" >/dev/null)
  cmake --build "$build_dir" -j"$(nproc)"
}
