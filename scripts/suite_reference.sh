#!/usr/bin/env bash
# Reference values f_ref of a suite's problems (docs/problems.md): for every family of the
# suite and every instance asked for, the best of TUNERS (default the paper's PSO and
# NLopt's CRS2, seed 1 each) at BUDGET evaluations (default 5000). Writes a CSV in the
# committed format (problem,instance,overrides,f_ref,tuner,budget,seed,date,status;
# overrides empty: the problem as the suite defines it) to OUT — by default a new
# runs/suite-reference-<suite>-<UTC time>.csv, never suites/<suite>_reference.csv: that file
# is rewritten only by `scripts/refresh_reference.sh suite_<suite>`. The file is written
# whole at the end; a line per run also goes to standard error as it ends.
#
#   scripts/suite_reference.sh SUITE [--budget N] [--instance K|K-L] [--tuners a,b,...] [--status final|provisional]
#                              [--out FILE] [--keep-runs DIR] [--jobs N]
#
# --keep-runs DIR keeps each run's summary.json (its best θ; the trace is dropped) in
# DIR/<family>/instance-<K>/<tuner, ':' as '_'>/, and takes a run already there instead of
# making it again, so an interrupted call given the same DIR goes on where it stopped
# (results/reference_runs/<suite> holds the committed ones; `scripts/reference_from_runs.py
# DIR` turns them into rows that name their run). --jobs N runs N tunes at once, each on
# cores/N threads (default 1 job on every core); a sequential tuner such as CRS2 uses one
# core, so --jobs 2 fills a 2-core machine. Every run is the same bit for bit whatever the
# jobs and threads, and PSO runs with --early-abandoning, which changes no result either.
# The binary is $AUVTUNE (default build/auvtune).
set -euo pipefail
caller="$PWD"
cd "$(dirname "$0")/.."
usage="usage: scripts/suite_reference.sh SUITE [--budget N] [--instance K|K-L] [--tuners a,b] [--status S] [--out FILE] [--keep-runs DIR] [--jobs N]"
suite="${1:?$usage}"
shift
budget=5000 instance=1 status=final out="" tuners="pso,nlopt:GN_CRS2_LM" keep="" jobs=1
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "suite_reference.sh: '$1' needs a value; $usage" >&2; exit 2; }
  case "$1" in
    --budget) budget="$2" ;;
    --instance) instance="$2" ;;
    --tuners) tuners="$2" ;;
    --status) status="$2" ;;
    --out) out="$2" ;;
    --keep-runs) keep="$2" ;;
    --jobs) jobs="$2" ;;
    *) echo "suite_reference.sh: unknown option '$1'; $usage" >&2; exit 2 ;;
  esac
  shift 2
done
case "$status" in final|provisional) ;; *) echo "suite_reference.sh: --status '$status': final or provisional" >&2; exit 2 ;; esac
[[ "$budget" =~ ^[1-9][0-9]*$ ]] || { echo "suite_reference.sh: --budget '$budget': a positive integer" >&2; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "suite_reference.sh: --jobs '$jobs': a positive integer" >&2; exit 2; }
if [[ "$instance" =~ ^([0-9]+)-([0-9]+)$ ]]; then first="${BASH_REMATCH[1]}" last="${BASH_REMATCH[2]}"
elif [[ "$instance" =~ ^[0-9]+$ ]]; then first="$instance" last="$instance"
else echo "suite_reference.sh: --instance '$instance': K or K-L" >&2; exit 2; fi
[ "$first" -le "$last" ] || { echo "suite_reference.sh: --instance '$instance': K-L with K <= L" >&2; exit 2; }
bin=build/auvtune  # of this checkout, unless $AUVTUNE names another (a relative path: from where this was started)
case "${AUVTUNE:-}" in "") ;; /*) bin="$AUVTUNE" ;; */*) bin="$caller/$AUVTUNE" ;; *) bin="$AUVTUNE" ;; esac
listing="$("$bin" problems --suite "$suite" --json)" || exit 2  # auvtune named the unknown suite
families="$(python3 -c 'import json,sys; print(" ".join(p["id"] for p in json.load(sys.stdin)))' <<< "$listing")"
count="$(python3 -c 'import json,sys; print(min(p["instances"] for p in json.load(sys.stdin)))' <<< "$listing")"
[ "$last" -le "$count" ] && [ "$first" -ge 1 ] || { echo "suite_reference.sh: --instance '$instance': suite '$suite' has instances 1-$count" >&2; exit 2; }
IFS=',' read -r -a tuner_list <<< "$tuners"
known="$("$bin" tune --list-tuners | cut -f1)"
for tuner in "${tuner_list[@]}"; do
  grep -qxF -- "$tuner" <<< "$known" || { echo "suite_reference.sh: --tuners: unknown tuner '$tuner' (auvtune tune --list-tuners)" >&2; exit 2; }
done
absolute() { case "$1" in /*) echo "$1" ;; *) echo "$caller/$1" ;; esac; }  # a path as the caller meant it
[ -z "$out" ] || out="$(absolute "$out")"
[ -z "$keep" ] || keep="$(absolute "$keep")"
stamp="$(date -u +%Y%m%dT%H%M%SZ)"
[ -n "$out" ] || { mkdir -p runs; out="runs/suite-reference-$suite-$stamp.csv"; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
runs="${keep:-$scratch/runs}"
threads=$(( $(nproc) / jobs )); [ "$threads" -ge 1 ] || threads=1

# One run: its summary in $runs/<family>/instance-<k>/<tuner>/, unless a finished one of the
# same settings is there already.
one_run() {
  local id="$1" k="$2" tuner="$3"
  local dir="$runs/${id#*/}/instance-$k/${tuner//:/_}"
  if [ -f "$dir/summary.json" ] && python3 - "$dir/summary.json" "$id" "$k" "$tuner" "$budget" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
sys.exit(0 if [s.get("problem"), str(s.get("instance")), s.get("tuner"), str(s.get("budget")), s.get("seed")] ==
         sys.argv[2:6] + [1] else 1)
EOF
  then echo "$id instance $k: $tuner kept in $dir" >&2; return 0; fi
  local abandon=(); [ "$tuner" = pso ] && abandon=(--early-abandoning)
  mkdir -p "$dir" || return 1
  "$bin" tune --problem "$id" --instance "$k" --tuner "$tuner" --budget "$budget" --seed 1 "${abandon[@]}" \
      --threads "$threads" --quiet --out "$dir" --force > /dev/null || return 1
  rm -f "$dir/trace.csv"
  echo "$id instance $k: $tuner done ($dir)" >&2
}
export -f one_run
export runs budget threads bin

for k in $(seq "$first" "$last"); do
  for id in $families; do
    for tuner in "${tuner_list[@]}"; do echo "$id $k $tuner"; done
  done
done > "$scratch/tasks"
# xargs stops at the first failing run (exit 255 from the child) and reports it.
xargs -P "$jobs" -L 1 bash -c 'one_run "$@" || exit 255' _ < "$scratch/tasks"

python3 - "$runs" "$scratch/tasks" "$tuners" "$budget" "$status" "$out.tmp.$$" <<'EOF'
import datetime, json, sys
runs, tasks, tuners, budget, status, out = sys.argv[1:]
best = {}
for line in open(tasks):
    pid, k, tuner = line.split()
    s = json.load(open(f"{runs}/{pid.split('/')[1]}/instance-{k}/{tuner.replace(':', '_')}/summary.json"))
    if (pid, k) not in best or s["best_cost"] < best[(pid, k)][0]:
        best[(pid, k)] = (s["best_cost"], tuner)
label = "best of " + " and ".join(tuners.split(","))
today = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
with open(out, "w") as f:
    f.write("problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n")
    for (pid, k), (cost, tuner) in best.items():
        f.write(f"{pid},{k},,{cost!r},{tuner} ({label}),{budget},1,{today},{status}\n")
EOF
mv "$out.tmp.$$" "$out"
echo "wrote $out"
