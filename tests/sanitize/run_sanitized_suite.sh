#!/usr/bin/env bash
# Builds a subset of the unit tests with AddressSanitizer and UndefinedBehaviorSanitizer
# in BUILD_DIR (configure_sanitized_build.sh: clang, -O1, the build the fuzzers use
# too) and runs them through CTest. Any ASan, LSan or UBSan report fails its test,
# and so this script (non-zero exit).
#
#   tests/sanitize/run_sanitized_suite.sh [BUILD_DIR] [TEST...]
#
# BUILD_DIR defaults to build-sanitize. The default subset (what scripts/test.sh
# runs in CI) is the input side: the model parser and its malformed corpus, hostile
# input (which runs the sanitized eomgen program too) and URDF import; and the
# structural order and the GiNaC-syntax printer, whose output must not depend on
# GiNaC's order (which differs in this build: other addresses). More unit tests can
# be named, e.g. lagrange_test newton_euler_test json_test; the ~30
# cpp_emitter_check executables are left out (each compiles generated code).
# LeakSanitizer uses tests/fuzz/lsan.supp (allocations inside GiNaC, CLN, urdfdom).
# The stack is raised to 64 MiB: ASan's red zones make the frames of the recursive
# expression walks several times larger than in a Release build.
#
# Environment: CC/CXX (default clang-14/clang++-14), JOBS (build and ctest, default 2).
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$source_dir/build-sanitize}
[ $# -gt 0 ] && shift
tests=("$@")
[ ${#tests[@]} -gt 0 ] || tests=(model_parser_test hostile_input_test urdf_import_test canonical_order_test ginac_syntax_test)
jobs=${JOBS:-2}

# Set before the build: CTest lists each test executable's tests by running it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$source_dir/tests/fuzz/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

start=$(date +%s)
bash "$source_dir/tests/sanitize/configure_sanitized_build.sh" "$build"
cmake --build "$build" -j"$jobs" --target eomgen "${tests[@]}"
built=$(date +%s)

ulimit -s 65536 2>/dev/null || ulimit -s unlimited 2>/dev/null || true
regex="^($(IFS='|'; echo "${tests[*]}"))\\."
status=0
(cd "$build" && ctest -j"$jobs" --output-on-failure -R "$regex") || status=$?
echo "sanitized suite (${tests[*]}): build $((built - start)) s, run $(($(date +%s) - built)) s, ctest status $status"
exit "$status"
