#!/usr/bin/env bash
# The one way to rewrite a committed reference under results/: every other command writes
# into a new runs/<command>-<UTC time> (git-ignored) or into an --out it is given, and
# refuses a non-empty one without --resume or --force.
#
#   scripts/refresh_reference.sh reproduction   # auvtune reproduce → results/reproduction
#   scripts/refresh_reference.sh compare        # the reference tournament → results/compare
#   scripts/refresh_reference.sh bench          # scripts/bench.sh → results/bench (benchmark JSON + summary.md)
#   scripts/refresh_reference.sh tournament_timing  # bench/tournament_timing.sh → results/tournament_timing (timing.md,
#                                               # the tournament's compare.md and wall/sessions.csv; ~8 min on 2 cores)
#   scripts/refresh_reference.sh tuners_smc     # scripts/tuners_on_smc.sh → results/tuners_smc
#   scripts/refresh_reference.sh python         # scripts/python_compare.sh → results/python
#   scripts/refresh_reference.sh fronts         # auvtune front (SMC, itae,effort, nsga2) → results/fronts
#   scripts/refresh_reference.sh suite_NAME     # scripts/suite_reference.sh NAME → suites/NAME_reference.csv: instances 2..
#                                               # from the runs kept in results/reference_runs/NAME (missing ones made);
#                                               # never above a committed row, lowered where a committed run's θ is better
#   scripts/refresh_reference.sh suite_paper    # instance 1: the best runs of results/compare (the nominal problem)
#   scripts/refresh_reference.sh suite_robust   # instance 1: the best runs of results/suite_robust
#   scripts/refresh_reference.sh reference_runs # every kept run under results/reference_runs made again (docs/problems.md),
#                                               # resumable (in runs/reference-runs-remake until all are done)
#   scripts/refresh_reference.sh tournament_realistic  # compare --suite realistic (5 seeds, budget 2000) → results/suite_realistic
#   scripts/refresh_reference.sh tournament_robust     # compare --suite robust (5 seeds, budget 2000) → results/suite_robust
#   scripts/refresh_reference.sh report_realistic      # its reports rebuilt from the runs (--report-only), e.g. after a new f_ref
#   scripts/refresh_reference.sh transfer       # scripts/transfer_table.py → results/suite_robust/transfer.csv
#   scripts/refresh_reference.sh reference_plot # scripts/reference_plot.py → results/reference_values (f_ref per instance)
#   scripts/refresh_reference.sh report_robust
#
# Each replaces what that command wrote there (--force) with the settings the committed
# files were made with; review the result with `git diff --stat results/` before
# committing it. Builds nothing: run scripts/setup.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
  reproduction) build/auvtune reproduce --out results/reproduction --force --threads 2 --seed 1 ;;
  compare) build/auvtune compare --controllers smc,sta,fsmc,pid --out results/compare --force ;;
  bench) bash scripts/bench.sh --out results/bench --force --no-build --repetitions 9 ;;
  tournament_timing)  # timed in a scratch directory; kept: what results/tournament_timing/README.md lists,
                      # assembled beside the committed folder and moved over it only when complete
    stage=runs/tournament-timing-remake new=results/tournament_timing.new
    rm -rf "$stage" "$new"
    bash bench/tournament_timing.sh "$stage"
    mkdir -p "$new/tournament/wall"
    cp results/tournament_timing/README.md "$stage/timing.md" "$new/"
    cp "$stage/tournament/compare.md" "$new/tournament/"
    cp "$stage/tournament/wall/sessions.csv" "$new/tournament/wall/"
    rm -rf results/tournament_timing && mv "$new" results/tournament_timing && rm -rf "$stage" ;;
  tuners_smc) bash scripts/tuners_on_smc.sh --out results/tuners_smc --force ;;
  python) bash scripts/python_compare.sh --out results/python --force ;;
  fronts) build/auvtune front --controller smc --objectives itae,effort --tuner nsga2 --budget 2000 --seed 1 \
            --threads 2 --out results/fronts/smc_itae_effort_nsga2 --force ;;
  tournament_realistic) build/auvtune compare --suite realistic --instance 1 --seeds 5 --budget 2000 \
            --out results/suite_realistic --force ;;
  tournament_robust) build/auvtune compare --suite robust --instance 1 --seeds 5 --budget 2000 \
            --out results/suite_robust --force ;;
  report_realistic|report_robust)
    build/auvtune compare --suite "${1#report_}" --instance 1 --seeds 5 --budget 2000 \
            --out "results/suite_${1#report_}" --report-only ;;
  reference_plot)  # the committed f_ref per instance, as a figure and its table
    rm -rf results/reference_values.new
    python3 scripts/reference_plot.py paper realistic realistic_effort robust --out results/reference_values.new
    rm -rf results/reference_values && mv results/reference_values.new results/reference_values ;;
  transfer)  # every suite tournament's best θ per family priced on the others (README, robust verdict)
    python3 scripts/transfer_table.py results/suite_realistic results/suite_robust --out results/suite_robust/transfer.csv ;;
  reference_runs)  # every kept run made again, into runs/reference-runs-remake first (resumable: an
                   # interrupted call given again goes on there), then moved over results/reference_runs
    stage=runs/reference-runs-remake
    mkdir -p "$stage"
    for dir in results/reference_runs/*/; do
      dir="${dir%/}" name="$(basename "$dir")"
      if [ -f "$dir/summary.json" ]; then  # a single kept run: made again from its own summary
        [ -f "$stage/$name/summary.json" ] && continue
        read -r problem instance tuner budget seed < <(python3 -c 'import json,sys; s = json.load(open(sys.argv[1]))
assert not s.get("tuner_options") and not s["run_key"].get("bounds"), "made with tuner options or bounds"
print(s["problem"], s["instance"], s["tuner"], s["budget"], s["seed"])' "$dir/summary.json")
        build/auvtune tune --problem "$problem" --instance "$instance" --tuner "$tuner" --budget "$budget" --seed "$seed" \
                --threads 2 --quiet --out "$stage/$name" --force > /dev/null
        rm -f "$stage/$name/trace.csv"  # the summary (best θ) is what a reference needs
      else  # a suite's kept runs (scripts/suite_reference.sh --keep-runs), the instances it has
        range="$(find "$dir" -path '*/instance-*' -prune -name 'instance-*' | sed 's/.*instance-//' | sort -n | sed -n '1p;$p' | paste -sd-)"
        rows="$(mktemp)"
        bash scripts/suite_reference.sh "$name" --instance "$range" --keep-runs "$stage/$name" --jobs 2 --out "$rows"
        rm -f "$rows"  # the runs are what this mode makes; suite_<name> turns them into rows
      fi
    done
    rm -rf results/reference_runs.old
    mv results/reference_runs results/reference_runs.old && mv "$stage" results/reference_runs && rm -rf results/reference_runs.old ;;
  # Reference files are built in a temporary copy and moved over the committed one only when
  # every step has succeeded. Instances 2.. of paper and robust, and every instance of the
  # other suites: PSO and CRS2 at budget 5000, seed 1, kept in results/reference_runs/<suite>
  # (scripts/suite_reference.sh --keep-runs: runs already there are checked and taken, missing
  # ones made — hours of this machine when none are there), each row naming its run. Instance 1
  # of paper is the nominal problem of the committed tournament, and a robust evaluation costs 4
  # rollouts: their instance-1 f_ref are the best runs of those tournaments. Every pair's best θ
  # is also priced on the problem's other instances (--all-instances), where it may be lower.
  suite_*)
    name="${1#suite_}" file="suites/${1#suite_}_reference.csv" tmp="$(mktemp)" kept="$(mktemp)"
    trap 'rm -f "$tmp" "$kept"' EXIT
    listing="$(build/auvtune problems --suite "$name" --json)" || exit 2  # auvtune named the unknown suite
    last="$(python3 -c 'import json,sys; print(min(p["instances"] for p in json.load(sys.stdin)))' <<< "$listing")"
    case "$name" in paper|robust) first=2 ;; *) first=1 ;; esac
    if [ "$last" -ge "$first" ]; then
      bash scripts/suite_reference.sh "$name" --instance "$first-$last" --keep-runs "results/reference_runs/$name" --jobs 2 \
          --out "$kept"
      python3 scripts/reference_from_runs.py "results/reference_runs/$name" --all-instances --need-tuners 2 --out "$kept"
    fi
    merge=(); [ -f "$file" ] && merge=(--merge "$file")
    [ -s "$kept" ] && merge+=(--merge "$kept")  # after the committed rows: on a tie the runs made now win
    case "$name" in
      paper) python3 scripts/reference_from_runs.py results/compare --plain-as paper --all-instances "${merge[@]}" --out "$tmp" ;;
      robust) python3 scripts/reference_from_runs.py results/suite_robust --all-instances "${merge[@]}" --out "$tmp" ;;
      *)  # then lowered to a better θ known from a committed tournament or reference run on the
          # same scenarios — its own (results/suite_NAME), one of another objective evaluated here
          # (--on), the robust set's θ priced here (--any-suite: any θ's value bounds the best), and
          # the kept single runs of results/reference_runs (docs/problems.md lists which decided)
        empty="$(mktemp -d)"
        python3 scripts/reference_from_runs.py "$empty" "${merge[@]}" --out "$tmp"
        rmdir "$empty"
        for dir in results/suite_*/ results/reference_runs/*/; do
          [ -d "$dir" ] || continue
          dir="${dir%/}" other="${dir#results/suite_}"
          other="${other#results/reference_runs/}"
          if [ "$other" = robust ]; then  # a set problem: its θ priced here at the same instance number
            python3 scripts/reference_from_runs.py "$dir" --on "$name" --any-suite --all-instances --merge "$tmp" --out "$tmp"
          elif [ "$other" = "$name" ]; then
            python3 scripts/reference_from_runs.py "$dir" --all-instances --merge "$tmp" --out "$tmp"
          else
            python3 scripts/reference_from_runs.py "$dir" --on "$name" --skip-mismatched --all-instances --merge "$tmp" --out "$tmp"
          fi
        done ;;
    esac
    mv "$tmp" "$file" ;;
  *) echo "refresh_reference.sh: unknown mode '${1:-}'" >&2; sed -n '2,27p' "$0" >&2; exit 2 ;;
esac
