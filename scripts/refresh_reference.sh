#!/usr/bin/env bash
# The one way to rewrite a committed reference under results/: every other command writes
# into a new runs/<command>-<UTC time> (git-ignored) or into an --out it is given, and
# refuses a non-empty one without --resume or --force.
#
#   scripts/refresh_reference.sh reproduction   # auvtune reproduce → results/reproduction
#   scripts/refresh_reference.sh compare        # the reference tournament → results/compare
#   scripts/refresh_reference.sh bench          # scripts/bench.sh → results/bench (benchmark JSON + summary.md)
#   scripts/refresh_reference.sh tuners_smc     # scripts/tuners_on_smc.sh → results/tuners_smc
#   scripts/refresh_reference.sh python         # scripts/python_compare.sh → results/python
#   scripts/refresh_reference.sh fronts         # auvtune front (SMC, itae,effort, nsga2) → results/fronts
#   scripts/refresh_reference.sh suite_NAME     # scripts/suite_reference.sh NAME → suites/NAME_reference.csv, then
#                                               # lowered where a committed run's θ is better on it
#   scripts/refresh_reference.sh suite_paper    # the best runs of results/compare (the nominal problem) → suites/paper_reference.csv
#   scripts/refresh_reference.sh suite_robust   # the best runs of results/suite_robust → suites/robust_reference.csv
#   scripts/refresh_reference.sh tournament_realistic  # compare --suite realistic (5 seeds, budget 2000) → results/suite_realistic
#   scripts/refresh_reference.sh tournament_robust     # compare --suite robust (5 seeds, budget 2000) → results/suite_robust
#
# Each replaces what that command wrote there (--force) with the settings the committed
# files were made with; review the result with `git diff --stat results/` before
# committing it. Builds nothing: run scripts/setup.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
  reproduction) build/auvtune reproduce --out results/reproduction --force --threads 2 --seed 1 ;;
  compare) build/auvtune compare --controllers smc,sta,fsmc,pid --out results/compare --force ;;
  bench) bash scripts/bench.sh --out results/bench --force --no-build ;;
  tuners_smc) bash scripts/tuners_on_smc.sh --out results/tuners_smc --force ;;
  python) bash scripts/python_compare.sh --out results/python --force ;;
  fronts) build/auvtune front --controller smc --objectives itae,effort --tuner nsga2 --budget 2000 --seed 1 \
            --threads 2 --out results/fronts/smc_itae_effort_nsga2 --force ;;
  tournament_realistic) build/auvtune compare --suite realistic --instance 1 --seeds 5 --budget 2000 \
            --out results/suite_realistic --force ;;
  tournament_robust) build/auvtune compare --suite robust --instance 1 --seeds 5 --budget 2000 \
            --out results/suite_robust --force ;;
  # The paper suite's instance 1 is the nominal problem of the committed tournament, and a
  # robust evaluation costs 4 rollouts: their f_ref are the best runs of those tournaments.
  suite_paper) python3 scripts/reference_from_runs.py results/compare --plain-as paper --out suites/paper_reference.csv ;;
  suite_robust) python3 scripts/reference_from_runs.py results/suite_robust --out suites/robust_reference.csv ;;
  # Any other suite: PSO and CRS2 at budget 5000 (scripts/suite_reference.sh), then lowered
  # to a better θ known from a committed tournament or reference run on the same scenarios —
  # its own (results/suite_NAME), one of another objective evaluated here (--on), and the
  # kept single runs of results/reference_runs (docs/problems.md lists which decided).
  suite_*) name="${1#suite_}" file="suites/${1#suite_}_reference.csv"
           bash scripts/suite_reference.sh "$name" --out "$file"
           for dir in results/suite_*; do
             other="${dir#results/suite_}"
             [ -d "$dir" ] && [ "$other" != robust ] || continue
             if [ "$other" = "$name" ]; then
               python3 scripts/reference_from_runs.py "$dir" --merge "$file" --out "$file"
             else
               python3 scripts/reference_from_runs.py "$dir" --on "$name" --skip-mismatched --merge "$file" --out "$file"
             fi
           done
           for run in results/reference_runs/*/; do
             python3 scripts/reference_from_runs.py "$run" --on "$name" --skip-mismatched --merge "$file" --out "$file"
           done ;;
  *) sed -n '2,21p' "$0" >&2; exit 2 ;;
esac
