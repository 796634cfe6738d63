#!/usr/bin/env bash
# Installs the Debian packages auvtune builds against (idempotent), then configures and
# builds a Release tree in build/. Used by the README's two commands and by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
pkgs=(build-essential cmake pkg-config
      libeigen3-dev libnlopt-cxx-dev libceres-dev libpagmo-dev libbenchmark-dev libbenchmark-tools
      libgtest-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libfuzzylite-dev libomp-dev
      gnuplot-nox valgrind python3 python3-scipy python3-numpy
      python3-dev pybind11-dev python3-pybind11 python3-pytest python3-optuna openmpi-bin libopenmpi-dev ccache)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build build -j"$(nproc)"
