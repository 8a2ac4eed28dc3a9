#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang (-DEOMGEN_FUZZ=ON, ASan +
# UBSan + libFuzzer) in BUILD_DIR and runs each for SECONDS on a copy of its seed
# corpus (tests/fuzz/corpus/<target>/). Exits non-zero when any fuzzer finds a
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
# Environment: CC/CXX (default clang-14/clang++-14), JOBS (build, default 2).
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

CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S "$source_dir" -B "$build" -DEOMGEN_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEOMGEN_BUILD_TESTS=OFF -DEOMGEN_BUILD_BENCH=OFF >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$fuzz_dir/lsan.supp:print_suppressions=0}

failed=()
for target in "${targets[@]}"; do
  corpus=$build/fuzz-corpus/$target
  findings=$build/fuzz-findings/$target
  rm -rf "$corpus" "$findings"
  mkdir -p "$corpus" "$findings"
  cp "$fuzz_dir/corpus/$target/"* "$corpus/"
  log=$findings/fuzz.log
  echo "== $target: ${seconds} s on $(ls "$corpus" | wc -l) seed inputs (log: $log)"
  status=0
  "$build/tests/fuzz/$target" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "   runs: ${runs:-?}, exit status $status"
  if [ "$status" -ne 0 ] || ls "$findings" | grep -qE '^(crash|leak|timeout|oom|slow-unit)-'; then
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
