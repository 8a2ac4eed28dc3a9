#!/usr/bin/env bash
# Installs (with apt-get, on Debian 12) every package eomgen needs to build, test,
# benchmark and render its documents. Packages already present are left alone.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libginac-dev libcln-dev ginac-tools libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  liburdfdom-dev libboost-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev valgrind time
  util-linux zlib1g  # setarch and a library to preload (tests/determinism_test.sh)
  clang clang-14 libclang-rt-14-dev llvm-14  # libFuzzer, sanitizers and llvm-symbolizer (tests/sanitize, tests/fuzz)
  clang-format  # the house style (.clang-format; git clang-format)
  procps  # pgrep and pkill (tests/cleanup_on_signal_test.sh)
  texlive-latex-base texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended
  poppler-utils gnuplot-nox
  python3 python3-numpy octave  # running the generated Python and MATLAB code (tests/target_emitters_test.cpp)
  chromium zlib1g-dev  # rendering the --html document and decoding its screenshot (tests/html_test.cpp)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
