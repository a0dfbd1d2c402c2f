#!/usr/bin/env bash
# A short fuzzing run of every target of the fuzz build (make fuzz, part of make test).
#   tests/fuzz/run.sh [BUILD_DIR]          default build/fuzz
#   FUZZ_SECONDS=20  time per target       FUZZ_JOBS=nproc  targets run at the same time
#   FUZZ_TARGETS="fuzz_session_file ..."   a subset
#   FUZZ_SEED=1      libFuzzer's seed: fixed, so that make test on a fresh clone tries the inputs it
#                    tried here (a slower machine a prefix of them); 0 for a new random one each run
# Each target starts from its committed seeds (corpus/<name>/, never written to) copied into
# BUILD_DIR/fuzz-corpus/<name>/, which keeps what earlier runs found. A crash, leak, timeout or failed
# invariant fails the run; the input is saved under BUILD_DIR/fuzz-artifacts/<name>/ and the command
# that reproduces it is printed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "${1:-$here/../../build/fuzz}" && pwd)"
seconds="${FUZZ_SECONDS:-20}"
seed="${FUZZ_SEED:-1}"
jobs="${FUZZ_JOBS:-$(nproc)}"
targets="${FUZZ_TARGETS:-fuzz_measurement_csv fuzz_pose_csv fuzz_session_file fuzz_tcp_text fuzz_frame}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

run_one() {
  local target="$1" name="${1#fuzz_}"
  local exe="$build/tests/fuzz/$target"
  local corpus="$build/fuzz-corpus/$name" artifacts="$build/fuzz-artifacts/$name/"
  local log="$build/fuzz-logs/$target.log"
  if [ ! -x "$exe" ]; then
    echo "fuzz: $exe is missing; build it with cmake --preset fuzz && cmake --build --preset fuzz" >&2
    return 1
  fi
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  cp "$here/corpus/$name/"* "$corpus/"
  local rc=0
  "$exe" "$corpus" -dict="$here/dict/$name.dict" -artifact_prefix="$artifacts" \
    -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -detect_leaks=1 -print_final_stats=1 \
    >"$log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "fuzz: $target FAILED (exit $rc); log $log" >&2
    grep -E "ERROR: |runtime error|fuzz invariant failed|SUMMARY|Test unit written" "$log" | head -20 >&2 || true
    local input
    input="$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)"
    [ -n "$input" ] && echo "fuzz: reproduce with: $exe $input" >&2
    return 1
  fi
  local runs
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")"
  echo "fuzz: $target ok: ${runs:-?} inputs in ${seconds} s, corpus $(ls "$corpus" | wc -l) files"
}
export -f run_one
export build here seconds seed

echo "fuzz: $targets, ${seconds} s each, $jobs at a time"
# xargs exits non-zero when any target failed.
printf '%s\n' $targets | xargs -P "$jobs" -I{} bash -c 'run_one {}'
