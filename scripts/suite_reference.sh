#!/usr/bin/env bash
# Reference values f_ref of a suite's problems (docs/problems.md): for every family of the
# suite, the best of the paper's PSO and NLopt's CRS2 (seed 1 each) at BUDGET evaluations
# (default 5000) on instance INSTANCE (default 1). Writes a CSV in the committed format
# (problem,instance,overrides,f_ref,tuner,budget,seed,date,status; overrides empty: the
# problem as the suite defines it) to OUT — by default a new
# runs/suite-reference-<suite>-<UTC time>.csv, never suites/<suite>_reference.csv: that file
# is rewritten only by `scripts/refresh_reference.sh suite_<suite>`.
#
#   scripts/suite_reference.sh SUITE [--budget N] [--instance K] [--status final|provisional] [--out FILE]
set -euo pipefail
cd "$(dirname "$0")/.."
suite="${1:?usage: scripts/suite_reference.sh SUITE [--budget N] [--instance K] [--status S] [--out FILE]}"
shift
budget=5000 instance=1 status=final out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --budget) budget="$2"; shift 2 ;;
    --instance) instance="$2"; shift 2 ;;
    --status) status="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "suite_reference.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
stamp="$(date -u +%Y%m%dT%H%M%SZ)"
[ -n "$out" ] || { mkdir -p runs; out="runs/suite-reference-$suite-$stamp.csv"; }
families="$(build/auvtune problems --suite "$suite" --json | python3 -c 'import json,sys; print(" ".join(p["id"] for p in json.load(sys.stdin)))')"
tmp="$(mktemp)"
echo "problem,instance,overrides,f_ref,tuner,budget,seed,date,status" > "$tmp"
for id in $families; do
  best="" best_tuner=""
  for tuner in pso nlopt:GN_CRS2_LM; do
    cost="$(build/auvtune tune --problem "$id" --instance "$instance" --tuner "$tuner" --budget "$budget" --seed 1 \
              --threads 2 --json --quiet | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["best_cost"]))')"
    echo "$id instance $instance: $tuner $cost" >&2
    if [ -z "$best" ] || python3 -c "import sys; sys.exit(0 if $cost < $best else 1)"; then best="$cost" best_tuner="$tuner"; fi
  done
  echo "$id,$instance,,$best,$best_tuner (best of pso and nlopt:GN_CRS2_LM),$budget,1,$(date -u +%Y-%m-%d),$status" >> "$tmp"
done
mv "$tmp" "$out"
echo "wrote $out"
