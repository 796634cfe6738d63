#!/usr/bin/env bash
# CPU time per evaluation of sequential tuners inside `auvtune compare`: CMA-ES and restarted
# Nelder-Mead, SEEDS seeds each, in one worker with their evaluations batched by the
# evaluation broker (the default runs per worker: 16 on a CPU with AVX-512, else 8) against
# one run per worker (--runs-per-worker 1). CPU time, not wall time, so that the ratio holds
# on a machine that is busy with other work; both variants make identical runs.
# Usage: [SEEDS=8] bash bench/compare_broker.sh [BUDGET] [CONTROLLER]
#   Each variant times its own fresh copy of build/auvtune (scripts/fresh_copy.bash);
#   AUVTUNE_BIN (relative to the repository root) names another binary, run as it is.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/fresh_copy.bash
budget=${1:-300}
controller=${2:-smc}
seeds=${SEEDS:-8}
require_auvtune compare_broker.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; remove_fresh_copies' EXIT
cpu() {  # user + system seconds of one compare
  local bin
  bin="$(auvtune_copy)"
  /usr/bin/time -f "%U %S" -o "$tmp/time" "$bin" compare --controllers "$controller" \
    --tuners pagmo:cmaes,restart:nlopt:LN_NELDERMEAD --seeds "$seeds" --budget "$budget" --threads 1 \
    --quiet --no-plots --out "$tmp/$1" "${@:2}" > /dev/null
  awk '{print $1 + $2}' "$tmp/time"
}
grouped=$(cpu grouped)
single=$(cpu single --runs-per-worker 1)
runs=$((2 * seeds))
evals=$((runs * budget))
awk -v g="$grouped" -v s="$single" -v n="$evals" -v r="$runs" -v c="$controller" 'BEGIN {
  printf "%s, %d runs x %d evaluations\n", c, r, n / r
  printf "  batched (default runs per worker): %7.2f s CPU  %6.2f ms per evaluation\n", g, 1000 * g / n
  printf "  one run per worker:                %7.2f s CPU  %6.2f ms per evaluation\n", s, 1000 * s / n
  printf "  ratio: %.2fx less CPU per evaluation\n", s / g
}'
if ! diff -q <(cd "$tmp/grouped/tables" && cat *.csv) <(cd "$tmp/single/tables" && cat *.csv) > /dev/null; then
  echo "tables differ between the two variants" >&2
  exit 1
fi
