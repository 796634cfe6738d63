#!/usr/bin/env bash
# Wall time of the reference tournament as it stood when its speed goal was set: SMC, STA
# and FSMC x 8 tuners (pso, random_search, GN_CRS2_LM over 10 seeds; GN_DIRECT_L,
# LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD, ceres:trust_region_numeric once each), budget 5000:
# 105 runs. It is made with the default execution (one worker per core, runs of one family
# batched through the evaluation broker) into OUT, then every run is checked against the
# run of the same key in the committed tournament (results/compare/runs: every field of
# summary.json that both have but the wall times, and the results, which every version
# has) and its convergence tables byte for byte, so the timing is of the same work. Writes OUT/timing.md: the machine, the load average before and
# after, wall and CPU time, the check's result.
# Usage: bash bench/tournament_timing.sh [OUT]   (default: a new runs/tournament-timing-<UTC time>)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${AUVTUNE_BIN:-build/auvtune}
out=${1:-runs/tournament-timing-$(date -u +%Y%m%dT%H%M%SZ)}
if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  echo "tournament_timing.sh: $out exists and is not empty (give a new directory)" >&2
  exit 2
fi
[ -x "$bin" ] || { echo "tournament_timing.sh: no $bin (run scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
tuners=pso,random_search,nlopt:GN_CRS2_LM,nlopt:GN_DIRECT_L,nlopt:LN_BOBYQA,nlopt:LN_SBPLX,nlopt:LN_NELDERMEAD,ceres:trust_region_numeric
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u +%FT%TZ)
/usr/bin/time -f "%e %U %S" -o "$out/time.txt" "$bin" compare --controllers smc,sta,fsmc --tuners "$tuners" \
  --seeds 10 --budget 5000 --quiet --out "$out/tournament"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
read -r wall user sys < "$out/time.txt"
check=$(python3 - "$out/tournament" results/compare <<'EOF'
import filecmp, glob, json, os, sys
new, ref = sys.argv[1], sys.argv[2]
RESULT_FIELDS = ("best_cost", "best_theta", "initial_cost", "iteration_best_cost", "evaluations_used", "validated")
runs = same = 0
differ = []
for path in sorted(glob.glob(os.path.join(new, "runs", "*", "*", "seed-*", "summary.json"))):
    rel = os.path.relpath(path, new)
    runs += 1
    if not os.path.exists(os.path.join(ref, rel)):
        differ.append(rel + " (not in the committed tournament)")
        continue
    a = json.load(open(path))
    b = json.load(open(os.path.join(ref, rel)))
    # The runs committed before run keys existed lack some bookkeeping fields; the results
    # are in every version, and every field both have must agree.
    fields = (set(a) & set(b)) - {"wall_time_s", "brief_report"}
    bad = [k for k in sorted(fields) if a[k] != b[k]]
    bad += [k + " missing" for k in RESULT_FIELDS if k not in fields]
    if bad:
        differ.append(rel + " (" + ", ".join(sorted(bad)) + ")")
    else:
        same += 1
curves = sorted(glob.glob(os.path.join(new, "tables", "curve_*.csv")))
curves_same = sum(filecmp.cmp(c, os.path.join(ref, "tables", os.path.basename(c)), shallow=False) for c in curves)
print(f"{same} of {runs} runs equal to the committed ones; {curves_same} of {len(curves)} convergence tables byte-identical")
for d in differ[:20]:
    print("differs: " + d)
sys.exit(0 if runs == 105 and same == runs and curves_same == len(curves) else 1)
EOF
) && status=0 || status=$?
cpu_model=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
cpu_family=$(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
{
  echo "# Reference tournament timing (105 runs x 5000 evaluations)"
  echo
  echo "- Started: $started; machine: $cpu_model (CPU family $cpu_family), $(nproc) CPUs; $("$bin" --version | head -1)"
  echo "- Command: \`$bin compare --controllers smc,sta,fsmc --tuners $tuners --seeds 10 --budget 5000 --quiet\`"
  echo "- Load average (1, 5, 15 min): before $load_before, after $load_after"
  echo "- Wall time: **$wall s**; CPU: $user s user, $sys s system"
  echo "- Check against results/compare: $check"
  echo
  echo "The report of this tournament is tournament/compare.md."
} > "$out/timing.md"
cat "$out/timing.md"
exit "$status"
