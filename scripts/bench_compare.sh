#!/usr/bin/env bash
# Compares a fresh benchmark JSON with the committed baseline using Google Benchmark's
# compare.py (Debian libbenchmark-tools) and fails if any benchmark got significantly
# slower.
#
#   scripts/bench_compare.sh BASELINE.json NEW.json [--threshold FRACTION] [--alpha P]
#   scripts/bench_compare.sh NAME            # results/bench/NAME.json vs a fresh run of
#                                            # build/NAME (9 repetitions, as the baseline; a fresh copy of
#                                            # the binary, as scripts/bench.sh runs) in a temp file
#
# A benchmark counts as a significant slowdown when compare.py's Mann-Whitney U test over
# the repetitions rejects "same distribution" (p < alpha, default 0.05) AND its median time grew by
# more than the threshold (default 0.10 = +10 %); real time for UseRealTime benchmarks,
# CPU time for the others. Exit 1 lists them; exit 0 otherwise. With 3 repetitions per
# side the two-sided U test cannot go below p = 0.1, so nothing could ever be flagged:
# scripts/bench.sh records 5 repetitions by default (smallest p = 0.008 for 5 vs 5), the
# committed baseline 9, and the fresh run here 9 too (compare.py takes the median change
# over as many repetitions as the shorter side has, and recommends 9+).
#
# compare.py imports scipy and numpy: they come from Debian (python3-scipy, python3-numpy,
# installed by scripts/setup.sh) for /usr/bin/python3, which is used explicitly so that a
# pyenv or venv python3 on PATH without them does not break the comparison.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/fresh_copy.bash  # NAME: a fresh copy of the binary, as scripts/bench.sh runs
compare=/usr/share/benchmark/compare.py
py=/usr/bin/python3
[ -f "$compare" ] || { echo "bench_compare: $compare missing (apt-get install libbenchmark-tools)" >&2; exit 2; }
"$py" -c "import scipy, numpy" 2>/dev/null ||
  { echo "bench_compare: $py lacks scipy/numpy (apt-get install python3-scipy python3-numpy)" >&2; exit 2; }

threshold=0.10
alpha=0.05
positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --threshold) threshold="$2"; shift 2 ;;
    --alpha) alpha="$2"; shift 2 ;;
    *) positional+=("$1"); shift ;;
  esac
done
tmp=""
if [ ${#positional[@]} -eq 1 ]; then
  name="${positional[0]}"
  baseline="results/bench/$name.json"
  tmp="$(mktemp --suffix=.json)"
  trap 'rm -f "$tmp"; remove_fresh_copies' EXIT
  bin="$(fresh_copy "$name")"
  "$bin" --benchmark_out="$tmp" --benchmark_out_format=json --benchmark_repetitions=9 \
    --benchmark_enable_random_interleaving=true --benchmark_display_aggregates_only=true >&2
  fresh="$tmp"
elif [ ${#positional[@]} -eq 2 ]; then
  baseline="${positional[0]}"
  fresh="${positional[1]}"
else
  sed -n '2,19p' "$0" >&2
  exit 2
fi

report="$(mktemp --suffix=.json)"
trap 'rm -f "$tmp" "$report"; remove_fresh_copies' EXIT
# Human-readable table on stdout, machine-readable diff for the verdict.
"$py" "$compare" -a --alpha "$alpha" --dump_to_json "$report" benchmarks "$baseline" "$fresh"
"$py" - "$report" "$threshold" "$alpha" <<'EOF'
import json, sys
report, threshold, alpha = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
slower = []
for b in json.load(open(report)):
    utest = b.get("utest") or {}
    # Threaded benchmarks (UseRealTime) are judged on real time, the others on CPU time,
    # which a busy shared machine disturbs less.
    field = "time" if b["name"].endswith("/real_time") else "cpu"
    p = utest.get(field + "_pvalue")
    meas = b.get("measurements") or []
    if not meas or p is None:
        continue  # an aggregate row, or too few repetitions for the U test: no verdict
    # One measurement per repetition pair: relative change new/old - 1.
    changes = sorted(m[field] for m in meas)
    median_change = changes[len(changes) // 2]
    if p < alpha and median_change > threshold:
        slower.append((b["name"], median_change, p))
if slower:
    print("\nSIGNIFICANT SLOWDOWNS (p < %g, median time > +%.0f %%):" % (alpha, 100 * threshold))
    for name, change, p in slower:
        print("  %-60s %+.1f %%  (p = %.4f)" % (name, 100 * change, p))
    sys.exit(1)
print("\nno significant slowdown (p < %g and > +%.0f %%)" % (alpha, 100 * threshold))
EOF
