#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz in BUILD_DIR (the sanitizer build of
# tests/sanitize/configure_sanitized_build.sh: clang, ASan + UBSan + libFuzzer, shared
# with the sanitized tests) and runs each for SECONDS on a copy of its seed corpus
# (tests/fuzz/corpus/<target>/), JOBS of them at a time (each fuzzer is one process
# on one core). Exits non-zero when any fuzzer finds a
# crash, a sanitizer report, an uncaught exception of an unexpected type, a leak
# or a hang (one input running over 10 s), or goes over 2 GiB of memory.
#
#   tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS [TARGET...]
#
# Findings are written to BUILD_DIR/fuzz-findings/<target>/ (crash-*, leak-*,
# timeout-*, oom-*), with each fuzzer's log beside them. Reproduce one with
#   BUILD_DIR/tests/fuzz/<target> BUILD_DIR/fuzz-findings/<target>/crash-...
# A finding found once stays found: copy the crash-* (leak-*, timeout-*) file into
# tests/fuzz/corpus/<target>/ under a name that says what it is, fix the bug in
# src/, and add a regression test (tests/malformed/ or tests/hostile_input_test.cpp).
# The corpus then replays it on every run.
#
# Environment: CC/CXX (default clang-14/clang++-14), JOBS (build, and fuzzers run at
# once; default 2).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD_DIR SECONDS [TARGET...]" >&2
  exit 2
fi
build=$1
seconds=$2
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(model_parser_fuzz expression_fuzz urdf_import_fuzz measurements_fuzz code_text_fuzz derive_fuzz)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
fuzz_dir=$source_dir/tests/fuzz

bash "$source_dir/tests/sanitize/configure_sanitized_build.sh" "$build"
cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$fuzz_dir/lsan.supp:print_suppressions=0}

# fuzz TARGET: one fuzzer's run; its exit status in its findings directory.
fuzz() {
  local target=$1
  local corpus=$build/fuzz-corpus/$target findings=$build/fuzz-findings/$target
  local status=0
  "$build/tests/fuzz/$target" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$findings/" >"$findings/fuzz.log" 2>&1 || status=$?
  echo "$status" >"$findings/status"
}

for target in "${targets[@]}"; do
  corpus=$build/fuzz-corpus/$target
  findings=$build/fuzz-findings/$target
  rm -rf "$corpus" "$findings"
  mkdir -p "$corpus" "$findings"
  cp "$fuzz_dir/corpus/$target/"* "$corpus/"
  echo "== $target: ${seconds} s on $(ls "$corpus" | wc -l) seed inputs (log: $findings/fuzz.log)"
  while [ "$(jobs -rp | wc -l)" -ge "${JOBS:-2}" ]; do wait -n || true; done
  fuzz "$target" &
done
wait

failed=()
for target in "${targets[@]}"; do
  findings=$build/fuzz-findings/$target
  log=$findings/fuzz.log
  status=$(cat "$findings/status" 2>/dev/null || echo "no status")
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "   $target: runs: ${runs:-?}, exit status $status"
  if [ "$status" != 0 ] || ls "$findings" | grep -qE '^(crash|leak|timeout|oom|slow-unit)-'; then
    # The report's start (what and where) and the input it was written to.
    { grep -m1 -A25 -E '^==[0-9]+== ?ERROR|^SUMMARY|deadly signal' "$log" || tail -25 "$log"
      grep -E "Test unit written to|^SUMMARY" "$log"; } >&2
    failed+=("$target")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found problems in: ${failed[*]} (see $build/fuzz-findings/)" >&2
  exit 1
fi
echo "fuzzing: ${#targets[@]} targets, no crash, leak or hang in ${seconds} s each"
