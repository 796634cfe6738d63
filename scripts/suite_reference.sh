#!/usr/bin/env bash
# Reference values f_ref of a suite's problems (docs/problems.md): for every family of the
# suite and every instance asked for, the best of TUNERS (default the paper's PSO and
# NLopt's CRS2, seed 1 each) at BUDGET evaluations (default 5000). Writes a CSV in the
# committed format (problem,instance,overrides,f_ref,tuner,budget,seed,date,status;
# overrides empty: the problem as the suite defines it) to OUT — by default a new
# runs/suite-reference-<suite>-<UTC time>.csv, never suites/<suite>_reference.csv: that file
# is rewritten only by `scripts/refresh_reference.sh suite_<suite>`. The file is written
# whole at the end; a row per (problem, instance) also goes to standard error as it is found.
#
#   scripts/suite_reference.sh SUITE [--budget N] [--instance K|K-L] [--tuners a,b,...] [--status final|provisional] [--out FILE]
set -euo pipefail
cd "$(dirname "$0")/.."
usage="usage: scripts/suite_reference.sh SUITE [--budget N] [--instance K|K-L] [--tuners a,b] [--status S] [--out FILE]"
suite="${1:?$usage}"
shift
budget=5000 instance=1 status=final out="" tuners="pso,nlopt:GN_CRS2_LM"
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "suite_reference.sh: '$1' needs a value; $usage" >&2; exit 2; }
  case "$1" in
    --budget) budget="$2" ;;
    --instance) instance="$2" ;;
    --tuners) tuners="$2" ;;
    --status) status="$2" ;;
    --out) out="$2" ;;
    *) echo "suite_reference.sh: unknown option '$1'; $usage" >&2; exit 2 ;;
  esac
  shift 2
done
case "$status" in final|provisional) ;; *) echo "suite_reference.sh: --status '$status': final or provisional" >&2; exit 2 ;; esac
if [[ "$instance" =~ ^([0-9]+)-([0-9]+)$ ]]; then first="${BASH_REMATCH[1]}" last="${BASH_REMATCH[2]}"
elif [[ "$instance" =~ ^[0-9]+$ ]]; then first="$instance" last="$instance"
else echo "suite_reference.sh: --instance '$instance': K or K-L" >&2; exit 2; fi
[ "$first" -le "$last" ] || { echo "suite_reference.sh: --instance '$instance': K-L with K <= L" >&2; exit 2; }
stamp="$(date -u +%Y%m%dT%H%M%SZ)"
[ -n "$out" ] || { mkdir -p runs; out="runs/suite-reference-$suite-$stamp.csv"; }
families="$(build/auvtune problems --suite "$suite" --json | python3 -c 'import json,sys; print(" ".join(p["id"] for p in json.load(sys.stdin)))')"
IFS=',' read -r -a tuner_list <<< "$tuners"
label="best of ${tuners//,/ and }"
tmp="$(mktemp)"
echo "problem,instance,overrides,f_ref,tuner,budget,seed,date,status" > "$tmp"
for k in $(seq "$first" "$last"); do
  for id in $families; do
    best="" best_tuner=""
    for tuner in "${tuner_list[@]}"; do
      cost="$(build/auvtune tune --problem "$id" --instance "$k" --tuner "$tuner" --budget "$budget" --seed 1 \
                --threads 2 --json --quiet | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["best_cost"]))')"
      echo "$id instance $k: $tuner $cost" >&2
      if [ -z "$best" ] || python3 -c "import sys; sys.exit(0 if $cost < $best else 1)"; then best="$cost" best_tuner="$tuner"; fi
    done
    echo "$id,$k,,$best,$best_tuner ($label),$budget,1,$(date -u +%Y-%m-%d),$status" >> "$tmp"
  done
done
mv "$tmp" "$out"
echo "wrote $out"
