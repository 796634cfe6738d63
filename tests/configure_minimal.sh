#!/usr/bin/env bash
# Configures the project with tests and benchmarks off and with CMake forbidden to find
# GoogleTest, Google Benchmark, Python and pybind11, and with no fuzzylite search at all;
# then checks that the generated build files mention none of them (so the Python module is
# simply not built). Configure only (seconds).
set -euo pipefail
src="$1"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work" -DAUVTUNE_BUILD_TESTS=OFF -DAUVTUNE_BUILD_BENCHMARKS=OFF \
      -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
      -DCMAKE_DISABLE_FIND_PACKAGE_Python3=ON -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON > "$work/configure.log" 2>&1
if grep -qE '^(GTest_DIR|benchmark_DIR|FUZZYLITE_LIB|FUZZYLITE_INCLUDE|pybind11_DIR)[:=]' "$work/CMakeCache.txt"; then
  grep -E '^(GTest_DIR|benchmark_DIR|FUZZYLITE_LIB|FUZZYLITE_INCLUDE|pybind11_DIR)[:=]' "$work/CMakeCache.txt"
  echo "configure_minimal: the minimal configuration refers to a test/benchmark dependency" >&2
  exit 1
fi
grep -q 'auvtune_cli' "$work/Makefile" || { echo "configure_minimal: no CLI target" >&2; exit 1; }
if grep -q 'auvtune_python' "$work/Makefile"; then
  echo "configure_minimal: the Python module is configured without pybind11" >&2; exit 1
fi
echo "configure_minimal: library and CLI configure without GoogleTest, Google Benchmark, fuzzylite"
