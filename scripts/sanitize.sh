#!/usr/bin/env bash
# Hardening stage of CI (docs/hardening.md), run by scripts/test.sh after the normal suite:
#   1. one clang build of the project in build-san with AddressSanitizer + UndefinedBehavior-
#      Sanitizer, warnings as errors in the project's own code, and the libFuzzer targets of
#      tests/fuzz;
#   2. the whole test suite in that build;
#   3. each fuzzer for a short bounded time on the seed corpus from configs/.
# Any warning, sanitizer report, failing test or fuzz crash fails the script (exit 1) with a
# line that says which part failed and how to rerun it.
#
#   scripts/sanitize.sh                                    all three, as CI runs them
#   LADRC_SANITIZE_PARTS=test scripts/sanitize.sh          build and test suite only
#   LADRC_SANITIZE_PARTS=fuzz LADRC_FUZZ_SECONDS=300 scripts/sanitize.sh   longer fuzzing
#   LADRC_SAN_CMAKE_ARGS="-D..."                           extra configure arguments
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$LADRC_ROOT/scripts/deps.sh"

ladrc_install_missing "${LADRC_SANITIZE_PACKAGES[@]}"

JOBS="${LADRC_JOBS:-$(nproc)}"
PARTS="${LADRC_SANITIZE_PARTS:-test fuzz}"
FUZZ_SECONDS="${LADRC_FUZZ_SECONDS:-30}"
SAN_DIR="${LADRC_SAN_DIR:-$LADRC_ROOT/build-san}"

fail() {
  echo "sanitize: FAIL: $*" >&2
  exit 1
}
took() { echo "== sanitize: $1 took $((SECONDS - $2)) s" >&2; }

# detect_leaks with no suppressions: clang's OpenMP runtime (libomp) leaves nothing for LSan to
# report, unlike GCC's libgomp, whose thread pool needed one. detect_stack_use_after_return
# costs a fifth of the run time and catches references to dead locals. halt_on_error with
# -fno-sanitize-recover makes every finding a failing test.
mkdir -p "$SAN_DIR"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Reports with file:line rather than bare addresses.
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && command -v llvm-symbolizer >/dev/null; then
  export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer)"
fi

# One build serves the suite and the fuzzers (docs/hardening.md has its measured times): clang,
# which libFuzzer needs anyway, so that the project compiles once instrumented rather than
# twice; optimisation levels are set per target by cmake/LadrcSanitizers.cmake. Benches are
# not built.
# Without MPI (LADRC_WITH_MPI=OFF): the MPI tests cannot run here (Open MPI's own allocations,
# in components it dlcloses, fail LeakSanitizer), and without them no rank is ever started, so
# the MPI code would only be compiled; the normal build compiles and tests it, and this build
# tests the tool as built without MPI, which scripts/no_mpi_check.sh only smoke-tests.
# Without pagmo2 (LADRC_WITH_PAGMO=OFF): a bench peer, not part of tuning; its adapter is
# built and tested in the normal build, and its headers (Boost, TBB) are the slowest to
# compile under instrumentation, for code that is not ours.
start=$SECONDS
targets=()
[[ " $PARTS " == *" test "* ]] && targets+=(ladrc_tests ladrc-tune)
[[ " $PARTS " == *" fuzz "* ]] && targets+=(fuzz_job fuzz_scenario fuzz_gains)
[ ${#targets[@]} -gt 0 ] || fail "LADRC_SANITIZE_PARTS='$PARTS' names no part (use: test, fuzz)"
echo "== sanitize: clang ASan+UBSan build in $SAN_DIR (${targets[*]})" >&2
# The sanitize preset of CMakePresets.json, in SAN_DIR.
(cd "$LADRC_ROOT" && cmake --preset sanitize -B "$SAN_DIR" ${LADRC_SAN_CMAKE_ARGS:-}) >"$SAN_DIR/configure.log" 2>&1 || {
  cat "$SAN_DIR/configure.log" >&2
  fail "configuring the clang ASan+UBSan build in $SAN_DIR (log above)"
}
cmake --build "$SAN_DIR" -j"$JOBS" --target "${targets[@]}" || fail \
  "the clang ASan+UBSan build (-Werror in the project's code) failed: the first error above names the
  file and line. clang warns about things g++ does not, so the normal build can pass where this one
  fails. Rerun: LADRC_SANITIZE_PARTS=test scripts/sanitize.sh"
took "build" "$start"

if [[ " $PARTS " == *" test "* ]]; then
  start=$SECONDS
  echo "== sanitize: test suite under ASan+UBSan" >&2
  # CliTuneAirframes re-tunes the Crazyflie and F450 jobs to compare with their shipped gains:
  # 155 s of CPU here for flights whose lag, delay and idle paths the sanitized unit tests
  # (batched_rollout, closed_loop, shipped_airframes) already fly; the release suite runs it.
  if ! (cd "$SAN_DIR" && ctest --output-on-failure -j"$JOBS" --timeout 600 -E '^CliTuneAirframes[.]'); then
    failed="$(cut -d: -f2 "$SAN_DIR/Testing/Temporary/LastTestsFailed.log" 2>/dev/null | tr '\n' ' ')"
    fail "test(s) failed under ASan+UBSan: ${failed:-see above}
  A sanitizer finding is the block above starting with '==ERROR: AddressSanitizer', 'ERROR: LeakSanitizer'
  or 'runtime error:' (UBSan), with the stack that caused it. Rerun one test:
  (cd $SAN_DIR && ctest -R '<name>' --output-on-failure)"
  fi
  took "test suite" "$start"
fi

if [[ " $PARTS " == *" fuzz "* ]]; then
  start=$SECONDS
  # Seeds: the shipped files of each kind and every input that ever crashed a parser. The
  # first corpus folder is where libFuzzer keeps what it finds; it lives in the build folder.
  # A dictionary of the keys and names the shipped configs use steers mutations towards
  # inputs that get past the first "unknown key".
  dict="$SAN_DIR/json.dict"
  {
    printf '"{"\n"}"\n"["\n"]"\n":"\n","\n"null"\n"true"\n"false"\n"1e400"\n"-0"\n"NaN"\n'
    grep -rhoE '"[A-Za-z_][A-Za-z0-9_./]*"' "$LADRC_ROOT/configs" --include='*.json' | sort -u | sed 's/"/\\"/g; s/.*/"&"/'
  } >"$dict"
  declare -A seeds=(
    [job]="$LADRC_ROOT/configs/paper.json $LADRC_ROOT/configs/quick.json"
    [scenario]="$LADRC_ROOT/configs/scenarios"
    [gains]="$LADRC_ROOT/configs/gains/hand_picked.json $LADRC_ROOT/configs/gains/paper_tuned.json"
  )
  # The three run at once: each is one process on one core, so on 2 cores three concurrent
  # runs of FUZZ_SECONDS do about the work of three runs of 2/3 of it one after the other, in
  # a third of the wall time of those.
  declare -A pids=()
  for parser in job scenario gains; do
    corpus="$SAN_DIR/corpus/$parser"
    mkdir -p "$corpus" "$SAN_DIR/artifacts"
    for seed in ${seeds[$parser]} "$LADRC_ROOT"/tests/fuzz/crashes/"$parser"-*; do
      [ -e "$seed" ] || continue
      if [ -d "$seed" ]; then cp "$seed"/*.json "$corpus"/; else cp "$seed" "$corpus"/; fi
    done
    echo "== sanitize: fuzz_$parser for ${FUZZ_SECONDS} s on $(ls "$corpus" | wc -l) inputs" >&2
    # -rss_limit_mb: a parser must not need gigabytes for a few kilobytes of JSON.
    "$SAN_DIR/bin/fuzz_$parser" "$corpus" -dict="$dict" -max_total_time="$FUZZ_SECONDS" -max_len=16384 \
      -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$SAN_DIR/artifacts/$parser-" \
      2>"$SAN_DIR/fuzz_$parser.log" &
    pids[$parser]=$!
  done
  crashed=()
  for parser in job scenario gains; do
    if wait "${pids[$parser]}"; then
      echo "== sanitize: fuzz_$parser: $(grep -hoE "stat::(number_of_executed_units|peak_rss_mb): *[0-9]+" "$SAN_DIR/fuzz_$parser.log" | sed 's/stat:://; s/: */ /' | tr '\n' ' ')" >&2
    else
      tail -60 "$SAN_DIR/fuzz_$parser.log" >&2
      crashed+=("$parser")
    fi
  done
  [ ${#crashed[@]} -eq 0 ] || fail "fuzz_${crashed[*]} found an input that crashes or hangs the parser (report above, whole log in
  $SAN_DIR/fuzz_<parser>.log); the input is in $SAN_DIR/artifacts/<parser>-*. Copy it to
  tests/fuzz/crashes/<parser>-<what-it-broke>.json (tests/fuzz_regression_test.cpp replays it), fix, and
  list it in docs/hardening.md"
  took "fuzzing" "$start"
fi
