#!/usr/bin/env bash
# What early abandoning saves: `tune` with and without --early-abandoning, the paper's PSO
# (or TUNER) at BUDGET evaluations on the 40 s scenario, one line per controller: CPU and
# wall time of both, the share of evaluations that stopped early, and a check that the two
# runs found the same best point (the flag must not change a result).
# Usage: bash bench/early_abandoning.sh [BUDGET] [TUNER] [CONTROLLERS...]
#   SUITE=robust bash bench/early_abandoning.sh 1000: the problems robust/<controller>
#   (instance 1) instead of the 40 s paper scenario.
#   Each run times its own fresh copy of build/auvtune (bench/fresh_copy.bash); AUVTUNE_BIN
#   (relative to the repository root) names another binary, run as it is.
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/fresh_copy.bash
budget=${1:-5000}
tuner=${2:-pso}
shift $(( $# > 2 ? 2 : $# ))
controllers=("$@")
[ ${#controllers[@]} -gt 0 ] || controllers=(smc sta fsmc pid)
[ -x "${AUVTUNE_BIN:-build/auvtune}" ] || { echo "early_abandoning.sh: no ${AUVTUNE_BIN:-build/auvtune} (run scripts/setup.sh)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; remove_auvtune_copies' EXIT
run() {  # controller label [flags]: writes $tmp/<label>.json and $tmp/<label>.time
  local bin what=(--controller "$1")
  bin="$(auvtune_copy)"
  [ -z "${SUITE:-}" ] || what=(--problem "$SUITE/$1")
  /usr/bin/time -f "%e %U %S" -o "$tmp/$2.time" "$bin" tune "${what[@]}" --tuner "$tuner" --budget "$budget" \
    --seed 1 --threads 2 --quiet --json "${@:3}" > "$tmp/$2.json"
}
echo "$tuner on ${SUITE:-the paper scenario}, budget $budget, seed 1, 2 threads ($(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))"
printf "%-5s %22s %22s %8s %10s\n" controller "full: wall / CPU s" "abandoning: wall / CPU" "CPU x" "abandoned"
for c in "${controllers[@]}"; do
  run "$c" "$c-full"
  run "$c" "$c-abandon" --early-abandoning
  python3 - "$tmp" "$c" <<'EOF'
import json, sys
tmp, c = sys.argv[1], sys.argv[2]
full, ab = (json.load(open(f"{tmp}/{c}-{k}.json")) for k in ("full", "abandon"))
tf, ta = ([float(x) for x in open(f"{tmp}/{c}-{k}.time").read().split()] for k in ("full", "abandon"))
if full["best_theta"] != ab["best_theta"] or full["best_cost"] != ab["best_cost"]:
    sys.exit(f"{c}: the runs differ (best {full['best_cost']} vs {ab['best_cost']})")
cpu_f, cpu_a = tf[1] + tf[2], ta[1] + ta[2]
share = ab["abandoned_evaluations"] / ab["evaluations_used"]
print(f"{c:<5} {tf[0]:10.2f} / {cpu_f:9.2f} {ta[0]:10.2f} / {cpu_a:9.2f} {cpu_f / cpu_a:8.2f} {100 * share:9.1f}%")
EOF
done
