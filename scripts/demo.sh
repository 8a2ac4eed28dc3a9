#!/usr/bin/env bash
# Installs what is missing, builds eomgen, and derives the built-in lecture arm.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target eomgen
./build/eomgen derive "$@"
