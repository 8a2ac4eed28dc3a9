#!/usr/bin/env bash
# Configures BUILD_DIR as the one sanitizer build that the sanitized tests
# (run_sanitized_suite.sh) and the fuzzers (tests/fuzz/run_fuzzers.sh) share:
# clang, every unit with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage counters (-DEOMGEN_FUZZ=ON), at -O1 with Eigen's assertions on (Debug
# without -O0), with line tables only for debug information (what the sanitizers'
# stack traces need for FILE:LINE; 10-20 % less compile time than full -g).
# Either script then builds only what it runs, so that the engine is compiled once
# for both. Warnings are not errors here (the Release build is where
# the project's warnings are checked; clang's set differs from gcc's).
#
#   tests/sanitize/configure_sanitized_build.sh BUILD_DIR
#
# Environment: CC/CXX (default clang-14/clang++-14). The configure log is BUILD_DIR.configure.log.
set -euo pipefail
build=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S "$source_dir" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS=-O1 -DCMAKE_CXX_FLAGS_DEBUG=-gline-tables-only -DEOMGEN_FUZZ=ON -DEOMGEN_WERROR=OFF \
  -DEOMGEN_BUILD_BENCH=OFF -DEOMGEN_BUILD_EXAMPLES=OFF \
  >"$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 1; }
