#!/usr/bin/env bash
# eomgen as an installed package: installs the build tree into WORK_DIR/prefix
# (cmake --install), then configures, builds and runs tests/install_consumer, a
# project of its own that finds it with find_package(eomgen), calls the library
# API (api_check) and compiles a header made by eomgen_generate() with the
# installed program (mass_check). Fails at the first step that fails.
#
# usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
cmake=$1
build=$2
source=$(cd "$3" && pwd)
work=$4

step() { echo "install_test: $*"; }

rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix

step "installing $build into $prefix"
"$cmake" --install "$build" --prefix "$prefix"
for f in bin/eomgen include/eomgen/eomgen.hpp lib/cmake/eomgen/eomgenConfig.cmake \
         lib/cmake/eomgen/eomgenConfigVersion.cmake lib/cmake/eomgen/eomgen_generate.cmake; do
    [[ -e $prefix/$f ]] || { echo "install_test: $prefix/$f is not installed" >&2; exit 1; }
done

step "configuring tests/install_consumer"
"$cmake" -S "$source/tests/install_consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" -DEXPECTED_PREFIX="$prefix" \
    -DMODEL="$source/models/two_link_planar.yaml"

step "building tests/install_consumer"
"$cmake" --build "$work/consumer" -j2

step "running api_check"
"$work/consumer/api_check"
step "running mass_check"
"$work/consumer/mass_check"
step "passed"
