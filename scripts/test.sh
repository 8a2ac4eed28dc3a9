#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite; then,
# in one sanitizer build (ASan + UBSan, clang; tests/sanitize/), the sanitized
# subset of the unit tests and the fuzzers (tests/fuzz/, EOMGEN_FUZZ_SECONDS each,
# default 60; 0 skips them). EOMGEN_SANITIZE=0 skips the sanitized tests. Any
# failure fails the command; the time of each phase is printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
phases=()
phase_start=$(date +%s)
phase_done() {  # NAME: the time since the previous phase ended
  local now
  now=$(date +%s)
  phases+=("$1 $((now - phase_start)) s")
  phase_start=$now
}
report() { printf 'test.sh phases: %s\n' "${phases[*]/%/;}" >&2; }
trap report EXIT

bash scripts/install-deps.sh
phase_done install
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DEOMGEN_WERROR=ON -DEOMGEN_BENCH_VARIANTS=OFF -DEOMGEN_LIBRARY_PCH=OFF
cmake --build build -j2
phase_done build
(cd build && ctest -j2 --output-on-failure "$@")
phase_done ctest
if [ "${EOMGEN_SANITIZE:-1}" != 0 ]; then
  bash tests/sanitize/run_sanitized_suite.sh build-sanitize
  phase_done sanitized-tests
fi
if [ "${EOMGEN_FUZZ_SECONDS:-60}" != 0 ]; then
  bash tests/fuzz/run_fuzzers.sh build-sanitize "${EOMGEN_FUZZ_SECONDS:-60}"
  phase_done fuzzers
fi
