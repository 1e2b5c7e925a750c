#!/usr/bin/env bash
# Hardening run (docs/hardening.md): the test suite under AddressSanitizer +
# UndefinedBehaviorSanitizer with warnings as errors in the project's code (build-asan), then
# the libFuzzer targets of tests/fuzz for a short bounded time each on the seed corpus from
# configs/ (build-fuzz). Any sanitizer report or fuzz crash fails the script.
#
#   scripts/sanitize.sh                 both parts
#   LADRC_FUZZ_SECONDS=60 scripts/sanitize.sh    longer fuzz runs (default 20 s per target)
#   LADRC_SANITIZE_PARTS=asan|fuzz      one part only
set -euo pipefail
LADRC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$LADRC_ROOT/scripts/deps.sh"

# clang for the fuzzers; its runtime libraries (libFuzzer, ASan) are a separate package.
ladrc_install_missing clang libclang-rt-14-dev

JOBS="${LADRC_JOBS:-2}"
PARTS="${LADRC_SANITIZE_PARTS:-asan fuzz}"
FUZZ_SECONDS="${LADRC_FUZZ_SECONDS:-20}"
ASAN_DIR="${LADRC_ASAN_DIR:-$LADRC_ROOT/build-asan}"
FUZZ_DIR="${LADRC_FUZZ_DIR:-$LADRC_ROOT/build-fuzz}"

# detect_leaks: our code must not leak; the one suppression is the OpenMP runtime's thread
# pool, which libgomp keeps until exit by design. halt_on_error with -fno-sanitize-recover
# makes every finding a failing test.
mkdir -p "$ASAN_DIR"
printf 'leak:libgomp.so\n' >"$ASAN_DIR/lsan.supp"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ASAN_DIR/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

if [[ " $PARTS " == *" asan "* ]]; then
  echo "== sanitize: ASan+UBSan build in $ASAN_DIR" >&2
  start=$SECONDS
  cmake -S "$LADRC_ROOT" -B "$ASAN_DIR" -DCMAKE_BUILD_TYPE=Release -DLADRC_BUILD_BENCH=OFF \
    -DLADRC_SANITIZE=address,undefined -DLADRC_WARNINGS_AS_ERRORS=ON >/dev/null
  cmake --build "$ASAN_DIR" -j"$JOBS"
  echo "== sanitize: test suite under ASan+UBSan" >&2
  (cd "$ASAN_DIR" && ctest --output-on-failure -j"$JOBS" --timeout 900)
  echo "== sanitize: ASan+UBSan part took $((SECONDS - start)) s" >&2
fi

if [[ " $PARTS " == *" fuzz "* ]]; then
  echo "== sanitize: libFuzzer build in $FUZZ_DIR" >&2
  start=$SECONDS
  cmake -S "$LADRC_ROOT" -B "$FUZZ_DIR" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
    -DLADRC_BUILD_TESTS=OFF -DLADRC_BUILD_BENCH=OFF -DLADRC_FUZZ=ON -DLADRC_SANITIZE=address,undefined >/dev/null
  cmake --build "$FUZZ_DIR" -j"$JOBS" --target fuzz_job fuzz_scenario fuzz_gains

  # Seeds: the shipped files of each kind and every input that ever crashed a parser. The
  # first corpus folder is where libFuzzer keeps what it finds; it lives in the build folder.
  # A dictionary of the keys and names the shipped configs use steers mutations towards
  # inputs that get past the first "unknown key".
  dict="$FUZZ_DIR/json.dict"
  {
    printf '"{"\n"}"\n"["\n"]"\n":"\n","\n"null"\n"true"\n"false"\n"1e400"\n"-0"\n"NaN"\n'
    grep -rhoE '"[A-Za-z_][A-Za-z0-9_./]*"' "$LADRC_ROOT/configs" --include='*.json' | sort -u | sed 's/"/\\"/g; s/.*/"&"/'
  } >"$dict"
  declare -A seeds=(
    [job]="$LADRC_ROOT/configs/paper.json $LADRC_ROOT/configs/quick.json"
    [scenario]="$LADRC_ROOT/configs/scenarios"
    [gains]="$LADRC_ROOT/configs/gains/hand_picked.json $LADRC_ROOT/configs/gains/paper_tuned.json"
  )
  for parser in job scenario gains; do
    corpus="$FUZZ_DIR/corpus/$parser"
    mkdir -p "$corpus" "$FUZZ_DIR/artifacts"
    for seed in ${seeds[$parser]} "$LADRC_ROOT"/tests/fuzz/crashes/"$parser"-*; do
      [ -e "$seed" ] || continue
      if [ -d "$seed" ]; then cp "$seed"/*.json "$corpus"/; else cp "$seed" "$corpus"/; fi
    done
    echo "== sanitize: fuzz_$parser for ${FUZZ_SECONDS} s on $(ls "$corpus" | wc -l) inputs" >&2
    # -rss_limit_mb: a parser must not need gigabytes for a few kilobytes of JSON.
    "$FUZZ_DIR/bin/fuzz_$parser" "$corpus" -dict="$dict" -max_total_time="$FUZZ_SECONDS" -max_len=16384 \
      -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$FUZZ_DIR/artifacts/$parser-" \
      2>"$FUZZ_DIR/fuzz_$parser.log" || {
      tail -60 "$FUZZ_DIR/fuzz_$parser.log" >&2
      echo "fuzz_$parser found a crash: see $FUZZ_DIR/artifacts/; add it to tests/fuzz/crashes/ as $parser-<what>.json" >&2
      exit 1
    }
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$FUZZ_DIR/fuzz_$parser.log" >&2 || true
  done
  echo "== sanitize: fuzz part took $((SECONDS - start)) s" >&2
fi
