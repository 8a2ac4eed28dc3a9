#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite; then
# the sanitized subset of the unit tests (ASan + UBSan, tests/sanitize/) and the
# fuzzers (tests/fuzz/, EOMGEN_FUZZ_SECONDS each, default 60; 0 skips them).
# EOMGEN_SANITIZE=0 skips the sanitized run. Any failure fails the command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
(cd build && ctest -j2 --output-on-failure "$@")
if [ "${EOMGEN_SANITIZE:-1}" != 0 ]; then
  bash tests/sanitize/run_sanitized_suite.sh build-sanitize
fi
if [ "${EOMGEN_FUZZ_SECONDS:-60}" != 0 ]; then
  bash tests/fuzz/run_fuzzers.sh build-fuzz "${EOMGEN_FUZZ_SECONDS:-60}"
fi
