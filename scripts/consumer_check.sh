#!/usr/bin/env bash
# The integration check of docs/integration.md, as a firmware developer would do it:
#   1. install the built project to a temporary prefix;
#   2. check that the installed runtime headers include nothing but the standard library
#      and each other (by file name, beside themselves);
#   3. tune two jobs with the installed ladrc-tune to get fresh gains.hpp files: configs/quick.json
#      (the paper's airframe, namespace tuned_gains) and configs/crazyflie.json (a real airframe
#      with motor lag and measurement delay, namespace crazyflie_gains) (and, in a build with
#      pagmo2, run a pagmo: peer, which it loads from its installed module);
#   4. copy examples/consumer out of the tree, configure it against the prefix alone
#      (find_package(ladrc CONFIG REQUIRED)), build it warning-free as C++17 without
#      exceptions, with the controller in float and in double, its include root -I PREFIX/include
#      alone, and a control/ folder of its own (every runtime header name, each an #error)
#      first on its include path, as a firmware with its own control/ code has;
#   5. fly the hover on the airframe each header records and fail unless the final position error
#      is below LADRC_CONSUMER_TOL (default 0.01 m). The paper's header is flown with the
#      controller in float and in double, the Crazyflie's in float (the microcontroller's scalar),
#      the consumer built with -DLADRC_GAINS_NAMESPACE=crazyflie_gains.
# Usage: scripts/consumer_check.sh [BUILD_DIR]: installs from a build tree that already has
# ladrc-tune built (test.sh passes its own); without one, builds the consumer preset of
# CMakePresets.json (the package alone, no tests or benches) in build-consumer/ first.
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${1:-${LADRC_BUILD_DIR:-}}"
if [ -z "$BUILD_DIR" ]; then
  (cd "$LADRC_ROOT" && cmake --preset consumer >/dev/null && cmake --build --preset consumer -j"$(nproc)" >/dev/null)
  BUILD_DIR="$LADRC_ROOT/build-consumer"
fi
TOL="${LADRC_CONSUMER_TOL:-0.01}"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/ladrc-consumer-XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
fail() { echo "consumer_check: FAIL: $*" >&2; exit 1; }

PREFIX="$WORK/prefix"
cmake --install "$BUILD_DIR" --prefix "$PREFIX" >/dev/null
[ -f "$PREFIX/share/ladrc/cmake/ladrcConfig.cmake" ] || fail "no package config installed"

# Every include of an installed header is <standard> (lower-case, no folder, no extension)
# or "<file>.hpp" installed beside it.
bad=0
while IFS= read -r line; do
  file="${line%%:*}"; inc="${line#*:}"
  if [[ "$inc" =~ \#[[:space:]]*include[[:space:]]*\<([a-z_]+)\> ]]; then continue; fi
  if [[ "$inc" =~ \#[[:space:]]*include[[:space:]]*\"([a-z_]+\.hpp)\" ]] &&
     [ -f "$(dirname "$file")/${BASH_REMATCH[1]}" ]; then continue; fi
  echo "  $file: $inc" >&2; bad=1
done < <(grep -rh --include='*.hpp' -H '^[[:space:]]*#[[:space:]]*include' "$PREFIX/include")
[ "$bad" -eq 0 ] || fail "an installed runtime header includes something beyond the standard library"

"$PREFIX/bin/ladrc-tune" tune "$LADRC_ROOT/configs/quick.json" --quiet --threads 2 --out "$WORK/gains" \
  || fail "tuning configs/quick.json"
"$PREFIX/bin/ladrc-tune" tune "$LADRC_ROOT/configs/crazyflie.json" --quiet --threads 2 --out "$WORK/gains-crazyflie" \
  || fail "tuning configs/crazyflie.json"
# A build with pagmo2 installs its pagmo: peers as a module the tool loads from beside itself
# (docs/optimizer.md): where the built tool runs one, the installed tool must too.
pagmo_run=(optimize --problem sphere --dim 2 --optimizer pagmo:cmaes --budget 20 --threads 1)
if "$BUILD_DIR/bin/ladrc-tune" "${pagmo_run[@]}" >/dev/null 2>&1; then
  "$PREFIX/bin/ladrc-tune" "${pagmo_run[@]}" >/dev/null || fail "the installed ladrc-tune cannot run its pagmo: peers"
fi
[ -f "$WORK/gains/gains.hpp" ] && [ -f "$WORK/gains-crazyflie/gains.hpp" ] || fail "tune wrote no gains.hpp"

cp -r "$LADRC_ROOT/examples/consumer" "$WORK/consumer"
# The firmware's own control/ folder, with the runtime's header names: were a runtime header
# (or the consumer) to reach a runtime header by "control/NAME.hpp", it would get one of these.
mkdir -p "$WORK/consumer/control"
for header in "$PREFIX"/include/ladrc/control/*.hpp; do
  echo "#error \"the firmware's own control/$(basename "$header"), not the runtime's\"" \
    >"$WORK/consumer/control/$(basename "$header")"
done
# Each case: the gains folder, the header's namespace, the controller scalar.
for case in "gains tuned_gains float" "gains tuned_gains double" "gains-crazyflie crazyflie_gains float"; do
  read -r gains namespace scalar <<<"$case"
  build="$WORK/build-$gains-$scalar"
  cmake -S "$WORK/consumer" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DLADRC_GAINS_DIR="$WORK/$gains" \
    -DLADRC_GAINS_NAMESPACE="$namespace" -DLADRC_CONSUMER_SCALAR="$scalar" -DLADRC_CONSUMER_STRICT=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    >"$WORK/configure-$gains-$scalar.log" 2>&1 || { cat "$WORK/configure-$gains-$scalar.log" >&2; fail "configuring the consumer"; }
  # The consumer must see the installed copy, never this source tree, through the prefix's
  # include root alone.
  if grep -q "$LADRC_ROOT" "$build/compile_commands.json"; then
    fail "the consumer's compile command refers to the source tree $LADRC_ROOT"
  fi
  if grep -q -- "-I$PREFIX/include/" "$build/compile_commands.json"; then
    fail "the consumer's include path reaches below $PREFIX/include"
  fi
  cmake --build "$build" >"$WORK/build-$gains-$scalar.log" 2>&1 || { cat "$WORK/build-$gains-$scalar.log" >&2; fail "building the consumer"; }
  out="$("$build/hover")" || fail "the consumer ($gains, $scalar) exited with $?"
  echo "$out" | sed "s/^/  consumer ($gains, $scalar): /"
  err="$(echo "$out" | sed -n 's/^final position error: //p' | sed 's/ m$//')"
  [ -n "$err" ] || fail "the consumer printed no final position error"
  awk -v e="$err" -v t="$TOL" 'BEGIN { exit !(e == e + 0 && e < t) }' \
    || fail "final position error $err m ($gains, $scalar) is not below $TOL m"
done
echo "consumer_check: OK (installed package, fresh gains.hpp of the paper's airframe and the Crazyflie's, every consumer within $TOL m)"
