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
[ "${#tuner_list[@]}" -ge 1 ] || { echo "suite_reference.sh: --tuners '$tuners': no tuner named" >&2; exit 2; }
for tuner in "${tuner_list[@]}"; do
  grep -qxF -- "$tuner" <<< "$known" || { echo "suite_reference.sh: --tuners: unknown tuner '$tuner' (auvtune tune --list-tuners)" >&2; exit 2; }
done
[ -z "$(printf '%s\n' "${tuner_list[@]}" | sort | uniq -d)" ] || { echo "suite_reference.sh: --tuners '$tuners': a tuner named twice" >&2; exit 2; }
absolute() { case "$1" in /*) echo "$1" ;; *) echo "$caller/$1" ;; esac; }  # a path as the caller meant it
[ -z "$out" ] || out="$(absolute "$out")"
[ -z "$keep" ] || keep="$(absolute "$keep")"
[ -z "$out" ] || [ -d "$(dirname "$out")" ] || { echo "suite_reference.sh: --out '$out': its directory does not exist" >&2; exit 2; }
stamp="$(date -u +%Y%m%dT%H%M%SZ)"
[ -n "$out" ] || { mkdir -p runs; out="runs/suite-reference-$suite-$stamp.csv"; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
runs="${keep:-$scratch/runs}"
threads=$(( $(nproc) / jobs )); [ "$threads" -ge 1 ] || threads=1

for k in $(seq "$first" "$last"); do
  for id in $families; do
    for tuner in "${tuner_list[@]}"; do echo "$id $k $tuner"; done
  done
done > "$scratch/tasks"

# Runs already kept: taken only if made with these settings (problem, instance, tuner, budget,
# seed 1, no tuner options or bounds) and if their best θ still gives their best cost on the
# problem as it is defined now (one rollout each; a changed scenario or model shows here).
# Anything else is refused before any work starts, and such a run is not overwritten.
while read -r id k tuner; do
  summary="$runs/${id#*/}/instance-$k/${tuner//:/_}/summary.json"
  [ -f "$summary" ] || continue
  why="$(python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
want = {"problem": sys.argv[2], "instance": int(sys.argv[3]), "tuner": sys.argv[4], "budget": int(sys.argv[5]), "seed": 1}
diff = [f"{k} {s.get(k)!r} (wanted {v!r})" for k, v in want.items() if s.get(k) != v]
if s.get("tuner_options"): diff.append("tuner options " + str(s["tuner_options"]))
if s.get("run_key", {}).get("bounds"): diff.append("bounds " + str(s["run_key"]["bounds"]))
print("; ".join(diff))' "$summary" "$id" "$k" "$tuner" "$budget")" || { echo "suite_reference.sh: $summary: unreadable" >&2; exit 2; }
  [ -z "$why" ] || { echo "suite_reference.sh: $summary was made with other settings: $why (use another --keep-runs)" >&2; exit 2; }
  got="$("$bin" simulate --problem "$id" --instance "$k" --params "$summary" --json | python3 -c 'import json, sys
j = json.load(sys.stdin); print(repr(j["problem_objective"]["value"] if "problem_objective" in j else j["objective"]))')" \
    || { echo "suite_reference.sh: $summary: its θ does not simulate on $id instance $k" >&2; exit 2; }
  cost="$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["best_cost"]))' "$summary")"
  [ "$got" = "$cost" ] || { echo "suite_reference.sh: $summary: best_cost $cost, but its θ gives $got on $id instance $k now (use another --keep-runs)" >&2; exit 2; }
done < "$scratch/tasks"

# One run: its summary in $runs/<family>/instance-<k>/<tuner>/, unless it is there already.
one_run() {
  local id="$1" k="$2" tuner="$3"
  local dir="$runs/${id#*/}/instance-$k/${tuner//:/_}"
  if [ -f "$dir/summary.json" ]; then echo "$id instance $k: $tuner kept in $dir" >&2; return 0; fi
  local abandon=(); [ "$tuner" = pso ] && abandon=(--early-abandoning)
  mkdir -p "$dir" || return 1
  # No summary there: at most what an interrupted tune left, which --force replaces.
  "$bin" tune --problem "$id" --instance "$k" --tuner "$tuner" --budget "$budget" --seed 1 "${abandon[@]}" \
      --threads "$threads" --quiet --out "$dir" --force > /dev/null || return 1
  rm -f "$dir/trace.csv"
  echo "$id instance $k: $tuner done ($dir)" >&2
}
export -f one_run
export runs budget threads bin

# A failing run does not stop the others (xargs waits for them, then exits 123), so no tune
# is left running behind this script and every finished run stays kept; set -e then ends the
# script here, before any CSV is written.
xargs -P "$jobs" -L 1 bash -c 'one_run "$@" || exit 1' _ < "$scratch/tasks"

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
