#!/usr/bin/env bash
# Runs the Google Benchmark binaries and writes results/bench/<name>.json
# (every repetition; the console shows the aggregates) plus results/bench/summary.md, the
# table of ratios computed by scripts/bench_summary.py.
#
#   scripts/bench.sh [--repetitions N (default 5)] [--filter REGEX] [--out DIR] [--no-build]
#
# Builds the benchmark targets first (Release tree in build/, as scripts/setup.sh makes).
# On a shared machine the figures move with the load: compare runs with
# scripts/bench_compare.sh, which tests significance over the repetitions.
set -euo pipefail
cd "$(dirname "$0")/.."
repetitions=5
filter=""
out=results/bench
build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) repetitions="$2"; shift 2 ;;
    --filter) filter="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    *) echo "bench.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
benchmarks=(rollout_benchmark controller_step_benchmark fuzzy_inference_benchmark)
if [ "$build" = 1 ]; then
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target "${benchmarks[@]}" -j"$(nproc)"
fi
mkdir -p "$out"
for b in "${benchmarks[@]}"; do
  echo "== $b" >&2
  args=(--benchmark_out="$out/$b.json" --benchmark_out_format=json
        --benchmark_repetitions="$repetitions" --benchmark_display_aggregates_only=true)
  [ -n "$filter" ] && args+=(--benchmark_filter="$filter")
  "build/$b" "${args[@]}"
done
python3 scripts/bench_summary.py "$out" --out "$out/summary.md"
