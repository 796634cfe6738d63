#!/usr/bin/env bash
# What early abandoning saves: `tune` with and without --early-abandoning, the paper's PSO
# (or TUNER) at BUDGET evaluations on the 40 s scenario, one line per controller: CPU and
# wall time of both, the share of evaluations that stopped early, and a check that the two
# runs found the same best point (the flag must not change a result).
# Usage: bash bench/early_abandoning.sh [BUDGET] [TUNER] [CONTROLLERS...]
#   SUITE=robust bash bench/early_abandoning.sh 1000: the problems robust/<controller>
#   (instance 1) instead of the 40 s paper scenario.
#   Each run times its own fresh copy of build/auvtune (scripts/fresh_copy.bash); AUVTUNE_BIN
#   (relative to the repository root) names another binary, run as it is. Each variant runs
#   REPEATS times (default 3; the times shown are the medians): one fresh copy in ten ran the
#   FSMC's 16-lane kernel 1.4x slower on 2026-12-25, so one run can be a slow file's.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/fresh_copy.bash
budget=${1:-5000}
tuner=${2:-pso}
shift $(( $# > 2 ? 2 : $# ))
controllers=("$@")
[ ${#controllers[@]} -gt 0 ] || controllers=(smc sta fsmc pid)
repeats=${REPEATS:-3}
[[ "$repeats" =~ ^[1-9][0-9]?$ ]] || { echo "early_abandoning.sh: REPEATS must be an integer in 1..99, got '$repeats'" >&2; exit 2; }
require_auvtune early_abandoning.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; remove_fresh_copies' EXIT
run() {  # controller label [flags]: writes $tmp/<label>.json and $tmp/<label>.time
  local bin what=(--controller "$1")
  bin="$(auvtune_copy)"
  [ -z "${SUITE:-}" ] || what=(--problem "$SUITE/$1")
  /usr/bin/time -f "%e %U %S" -o "$tmp/$2.time" "$bin" tune "${what[@]}" --tuner "$tuner" --budget "$budget" \
    --seed 1 --threads 2 --quiet --json "${@:3}" > "$tmp/$2.json"
}
echo "$tuner on ${SUITE:-the paper scenario}, budget $budget, seed 1, 2 threads ($(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)); medians of $repeats runs"
printf "%-5s %22s %22s %8s %10s\n" controller "full: wall / CPU s" "abandoning: wall / CPU" "CPU x" "abandoned"
for c in "${controllers[@]}"; do
  for r in $(seq "$repeats"); do  # alternating, so that a slow phase of the machine hits both
    run "$c" "$c-full-$r"
    run "$c" "$c-abandon-$r" --early-abandoning
  done
  python3 - "$tmp" "$c" "$repeats" <<'EOF'
import json, statistics, sys
tmp, c, repeats = sys.argv[1], sys.argv[2], int(sys.argv[3])
kinds = ("full", "abandon")
runs = {k: [json.load(open(f"{tmp}/{c}-{k}-{r}.json")) for r in range(1, repeats + 1)] for k in kinds}
times = {k: [[float(x) for x in open(f"{tmp}/{c}-{k}-{r}.time").read().split()] for r in range(1, repeats + 1)]
         for k in kinds}
first = runs["full"][0]
for k in kinds:
    for r in runs[k]:
        if r["best_theta"] != first["best_theta"] or r["best_cost"] != first["best_cost"]:
            sys.exit(f"{c}: the runs differ (best {first['best_cost']} vs {r['best_cost']}, {k})")
wall = {k: statistics.median(t[0] for t in times[k]) for k in kinds}
cpu = {k: statistics.median(t[1] + t[2] for t in times[k]) for k in kinds}
ab = runs["abandon"][0]
share = ab["abandoned_evaluations"] / ab["evaluations_used"]
print(f"{c:<5} {wall['full']:10.2f} / {cpu['full']:9.2f} {wall['abandon']:10.2f} / {cpu['abandon']:9.2f} "
      f"{cpu['full'] / cpu['abandon']:8.2f} {100 * share:9.1f}%")
EOF
done
