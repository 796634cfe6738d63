#!/usr/bin/env bash
# Runs the Google Benchmark binaries and writes DIR/<name>.json (every repetition; the
# console shows the aggregates), DIR/cores.json (each CPU's speed before and after) and
# DIR/summary.md, the table of ratios computed by scripts/bench_summary.py. DIR is a new
# runs/bench-<UTC time> unless --out is given; a non-empty --out needs --force. The
# committed baseline results/bench (which scripts/bench_compare.sh compares against) is
# refreshed only by scripts/refresh_reference.sh bench.
#
#   scripts/bench.sh [--repetitions N (default 5)] [--filter REGEX] [--out DIR [--force]] [--no-build]
#
# Builds the benchmark targets first (Release tree in build/, as scripts/setup.sh makes).
# On a shared machine the figures move with the load: compare runs with
# scripts/bench_compare.sh, which tests significance over the repetitions.
set -euo pipefail
cd "$(dirname "$0")/.."
repetitions=5
filter=""
out=""
force=0
build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) repetitions="$2"; shift 2 ;;
    --filter) filter="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --force) force=1; shift ;;
    --no-build) build=0; shift ;;
    *) echo "bench.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ -z "$out" ]; then
  out="runs/bench-$(date -u +%Y%m%d-%H%M%S)"
  n=2; base="$out"
  while [ -e "$out" ]; do out="$base-$n"; n=$((n + 1)); done
elif [ -e "$out" ] && [ ! -d "$out" ]; then
  echo "bench.sh: --out $out is not a directory" >&2; exit 2
elif [ -d "$out" ] && [ -n "$(ls -A "$out")" ] && [ "$force" != 1 ]; then
  echo "bench.sh: --out $out is not empty: add --force to replace its benchmark files (or give another --out)" >&2
  exit 2
fi
benchmarks=(rollout_benchmark controller_step_benchmark fuzzy_inference_benchmark)
if [ "$build" = 1 ]; then
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target "${benchmarks[@]}" -j"$(nproc)"
fi
mkdir -p "$out"
# Each binary runs from a fresh copy (scripts/fresh_copy.bash: byte-identical files ran the
# 16-lane FSMC kernel up to 1.6x apart, so a run from a copy is an independent draw).
source scripts/fresh_copy.bash
trap remove_fresh_copies EXIT
declare -A copy
for b in "${benchmarks[@]}"; do copy[$b]="$(fresh_copy "$b")"; done
# Each CPU's speed before and after (scripts/core_check.py: the straightforward rollout pinned
# to each), into DIR/cores.json, which the summary reports: a slow core bounds every 2-thread
# figure, and the single-thread ones depend on where they ran.
cores_before="$(python3 scripts/core_check.py "${copy[rollout_benchmark]}")"
for b in "${benchmarks[@]}"; do
  echo "== $b" >&2
  # Repetitions in random order across the benchmarks: a burst of load on a shared machine
  # then spreads over all of them instead of taking several repetitions of one.
  args=(--benchmark_out="$out/$b.json" --benchmark_out_format=json
        --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true
        --benchmark_display_aggregates_only=true)
  [ -n "$filter" ] && args+=(--benchmark_filter="$filter")
  "${copy[$b]}" "${args[@]}"
done
cores_after="$(python3 scripts/core_check.py "${copy[rollout_benchmark]}")"
printf '{"benchmark": "BM_RolloutStraightforward/smc", "before": %s, "after": %s}\n' \
  "$cores_before" "$cores_after" > "$out/cores.json"
python3 scripts/bench_summary.py "$out" --out "$out/summary.md"
echo "bench.sh: wrote $out/summary.md"
