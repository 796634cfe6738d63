#!/usr/bin/env bash
# Every registered tuner on the SMC objective at the paper's budget (5000), one seed:
# the table in the README. Writes DIR/<tuner>/{summary.json,trace.csv} and DIR/table.md,
# DIR a new runs/tuners_smc-<UTC time> unless --out is given. Reuses the finished runs in
# an --out DIR (delete a tuner's folder to redo it), --force redoes them all. The committed
# results/tuners_smc is refreshed only by scripts/refresh_reference.sh tuners_smc.
#
#   scripts/tuners_on_smc.sh [--out DIR] [--force]      (SEED, BUDGET from the environment)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/auvtune
out=""
force=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --force) force=1; shift ;;
    *) echo "tuners_on_smc.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || out="runs/tuners_smc-$(date -u +%Y%m%d-%H%M%S)"
seed=${SEED:-1}
budget=${BUDGET:-5000}
mkdir -p "$out"
for t in $($bin tune --list-tuners | cut -f1); do
  d="$out/${t//:/_}"
  args=()
  if [ "$force" = 1 ]; then args=(--force); elif [ -f "$d/summary.json" ]; then continue; fi
  echo "== $t" >&2
  $bin tune --controller smc --tuner "$t" --budget "$budget" --seed "$seed" --threads 2 --quiet --out "$d" "${args[@]}" ||
    echo "$t failed" >&2
done
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
rows = []
for d in sorted(os.listdir(out)):
    p = os.path.join(out, d, "summary.json")
    if not os.path.exists(p): continue
    s = json.load(open(p))
    v = s.get("validated", {})
    rows.append((s["best_cost"], s["tuner"], s["evaluations_used"], s["gradient_evaluations"], s["wall_time_s"],
                 v.get("mean", float("nan")), v.get("stddev", float("nan")), s["termination_reason"]))
rows.sort()
with open(os.path.join(out, "table.md"), "w") as f:
    f.write("| tuner | best O(θ) | validated mean ± sd | evals (grad) | wall s | stop |\n|---|---|---|---|---|---|\n")
    for r in rows:
        f.write(f"| {r[1]} | {r[0]:.4f} | {r[5]:.4f} ± {r[6]:.4f} | {r[2]} ({r[3]}) | {r[4]:.1f} | {r[7]} |\n")
print(open(os.path.join(out, "table.md")).read())
PY
echo "tuners_on_smc.sh: wrote $out/table.md" >&2
