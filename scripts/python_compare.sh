#!/usr/bin/env bash
# Python optimisers beside auvtune's tuners on one problem: scipy's differential evolution
# (vectorised), Nelder–Mead restarts and Optuna's TPE (python/examples/, each seed an
# auvtune.Run directory), then `auvtune compare --include` ranks them with pso and
# random_search. Writes DIR/python/<algorithm>-<seed>/ and DIR/compare/ (compare.md,
# tables, plots, ioh), DIR a new runs/python_compare-<UTC time> unless --out is given.
# Reuses the finished Python runs of an --out DIR; --force redoes them (and the compare).
# The committed results/python is refreshed only by scripts/refresh_reference.sh python.
#
#   scripts/python_compare.sh [--out DIR] [--force]   (SEEDS=3, BUDGET=1000, THREADS=2 from the environment)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/auvtune
py=${PYTHON:-/usr/bin/python3}  # Debian's python3-scipy/numpy/optuna are for /usr/bin/python3
out=""
force=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --force) force=1; shift ;;
    *) echo "python_compare.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || out="runs/python_compare-$(date -u +%Y%m%d-%H%M%S)"
seeds=${SEEDS:-3}
budget=${BUDGET:-1000}
threads=${THREADS:-2}
export PYTHONPATH="$PWD/build/python${PYTHONPATH:+:$PYTHONPATH}"
"$py" -c "import auvtune, scipy, optuna" ||
  { echo "python_compare.sh: $py cannot import auvtune, scipy and optuna (build the module; scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out/python"
includes=()
for seed in $(seq 1 "$seeds"); do
  for algo in de nelder_mead tpe; do
    d="$out/python/$algo-$seed"
    includes+=(--include "$d")
    args=()
    if [ "$force" = 1 ]; then args=(--force); elif [ -f "$d/summary.json" ]; then continue; fi
    case "$algo" in
      de) script=(python/examples/scipy_de.py) ;;
      nelder_mead) script=(python/examples/scipy_minimize_restarts.py --method Nelder-Mead) ;;
      tpe) script=(python/examples/optuna_tpe.py) ;;
    esac
    echo "== $algo seed $seed" >&2
    "$py" "${script[@]}" --problem paper/smc --budget "$budget" --seed "$seed" --threads "$threads" --out "$d" "${args[@]}"
  done
done
cargs=(--resume)
[ "$force" = 1 ] && cargs=(--force)
[ -e "$out/compare" ] || cargs=()
"$bin" compare --controllers smc --tuners pso,random_search --seeds "$seeds" --budget "$budget" --threads "$threads" \
  --quiet --out "$out/compare" "${cargs[@]}" "${includes[@]}"
