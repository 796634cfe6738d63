#!/usr/bin/env bash
# Wall time of the reference tournament's 105 runs as they stood when its speed goal was
# set: SMC, STA and FSMC x 8 tuners (pso, random_search, GN_CRS2_LM over 10 seeds;
# GN_DIRECT_L, LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD, ceres:trust_region_numeric once each),
# budget 5000, made with the default execution (one worker per core, runs of one family
# batched through the evaluation broker) into OUT/tournament. Then every run is checked
# against the run of the same key in the committed tournament (results/compare/runs: every
# field of summary.json that both have, but the wall time and the one-line report, must be
# equal, and the result fields must be there) and its 24 convergence tables byte for byte
# against results/compare/tables, so the timing is of the same work. Writes OUT/timing.md:
# the machine, the code version, the load average before and after, wall and CPU time, the
# check's result.
#
# Usage: bash bench/tournament_timing.sh [OUT]
#   OUT: a new or empty directory, relative to the repository root (default: a new
#   runs/tournament_timing-<UTC time>). Exit 0: timed and checked; 1: the tournament failed
#   or a run differs; 2: OUT is in use or no binary.
#   The tournament runs from a fresh copy of build/auvtune (scripts/fresh_copy.bash); AUVTUNE_BIN
#   (relative to the repository root) names another binary, run as it is.
# scripts/refresh_reference.sh tournament_timing makes the committed results/tournament_timing.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/fresh_copy.bash
shown_bin=${AUVTUNE_BIN:-build/auvtune}
if [ $# -ge 1 ]; then
  out=$1
else
  out="runs/tournament_timing-$(date -u +%Y%m%d-%H%M%S)"
  n=2; base="$out"
  while [ -e "$out" ]; do out="$base-$n"; n=$((n + 1)); done
fi
if [ -e "$out" ] && [ ! -d "$out" ]; then
  echo "tournament_timing.sh: $out is a file in the way (give a new directory)" >&2
  exit 2
fi
if [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
  echo "tournament_timing.sh: $out is not empty (give a new directory)" >&2
  exit 2
fi
require_auvtune tournament_timing.sh
trap remove_fresh_copies EXIT
bin="$(auvtune_copy)"
copy_note=""
[ -n "${AUVTUNE_BIN:-}" ] || copy_note=" (from a fresh copy of the file, scripts/fresh_copy.bash)"
mkdir -p "$out"
tuners=pso,random_search,nlopt:GN_CRS2_LM,nlopt:GN_DIRECT_L,nlopt:LN_BOBYQA,nlopt:LN_SBPLX,nlopt:LN_NELDERMEAD,ceres:trust_region_numeric
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u +%FT%TZ)
if ! /usr/bin/time -f "%e %U %S" -o "$out/time.txt" "$bin" compare --controllers smc,sta,fsmc --tuners "$tuners" \
       --seeds 10 --budget 5000 --quiet --out "$out/tournament"; then
  echo "tournament_timing.sh: the tournament failed (its runs are in $out/tournament; time again into a new OUT)" >&2
  exit 1
fi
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
        differ.append(rel + " (" + ", ".join(bad) + ")")
    else:
        same += 1
curves = sorted(glob.glob(os.path.join(new, "tables", "curve_*.csv")))
curves_same = 0
for c in curves:
    committed = os.path.join(ref, "tables", os.path.basename(c))
    if not os.path.exists(committed):
        differ.append(os.path.relpath(c, new) + " (not in the committed tournament)")
    elif filecmp.cmp(c, committed, shallow=False):
        curves_same += 1
    else:
        differ.append(os.path.relpath(c, new) + " (differs)")
print(f"{same} of {runs} runs equal to the committed ones; {curves_same} of {len(curves)} convergence tables byte-identical")
for d in differ[:20]:
    print("differs: " + d)
sys.exit(0 if runs == 105 and same == runs and len(curves) == 24 and curves_same == 24 else 1)
EOF
) && status=0 || status=$?
cpu_model=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//' || true)
cpu_family=$(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//' || true)
version=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
[ -z "$(git status --porcelain --untracked-files=no 2>/dev/null)" ] || version="$version with uncommitted changes"
{
  echo "# Reference tournament timing (105 runs x 5000 evaluations)"
  echo
  echo "- Started: $started; machine: ${cpu_model:-unknown} (CPU family ${cpu_family:-unknown}), $(nproc) CPUs"
  echo "- Code: $version; $("$bin" --version | head -1)"
  echo "- Command: \`$shown_bin compare --controllers smc,sta,fsmc --tuners $tuners --seeds 10 --budget 5000 --quiet\`$copy_note"
  echo "- Load average (1, 5, 15 min): before $load_before, after $load_after"
  echo "- Wall time: **$wall s**; CPU: $user s user, $sys s system"
  echo "- Check against results/compare: $(printf '%s\n' "$check" | sed '2,$s/^/  - /')"
  echo
  echo "The tournament's own report is tournament/compare.md."
} > "$out/timing.md"
cat "$out/timing.md"
exit "$status"
