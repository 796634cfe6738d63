#!/usr/bin/env bash
# Deterministic performance regression check (runs in CI as the ctest test
# callgrind_regression): counts the instructions (Ir) that bench/callgrind_rollout.cpp
# executes inside callgrind_workload() under valgrind's callgrind tool, and compares them
# with the committed baseline results/bench/callgrind_baseline.txt.
#
#   scripts/callgrind_check.sh BINARY            # fail (exit 1) if Ir > baseline · (1 + threshold)
#   scripts/callgrind_check.sh BINARY --update   # rewrite the baseline with this count
#
# Threshold: AUVTUNE_CALLGRIND_THRESHOLD (fraction, default 0.05 = +5 %). An instruction
# count does not depend on the load of the machine, only on the code, the compiler and its
# flags: the baseline belongs to the toolchain of the project's machines (Debian 12,
# g++ 12, -march=x86-64-v3); after a deliberate change, run with --update and commit.
# Exit 77 (ctest: skipped) when valgrind is not installed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
baseline="$root/results/bench/callgrind_baseline.txt"
threshold="${AUVTUNE_CALLGRIND_THRESHOLD:-0.05}"
binary="${1:-}"
update=0
[ "${2:-}" = "--update" ] && update=1
if [ -z "$binary" ] || [ ! -x "$binary" ]; then
  echo "usage: callgrind_check.sh BINARY [--update]  (BINARY = build/callgrind_rollout)" >&2
  exit 2
fi
if ! command -v valgrind >/dev/null 2>&1; then
  echo "callgrind_check: SKIPPED, valgrind is not installed (apt-get install valgrind)" >&2
  exit 77
fi
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect=callgrind_workload \
  "$binary" >/dev/null 2>"$out.log" || { cat "$out.log" >&2; rm -f "$out.log"; exit 1; }
rm -f "$out.log"
ir="$(awk '/^(summary|totals):/ {print $2; exit}' "$out")"
[ -n "$ir" ] || { echo "callgrind_check: no instruction count in the callgrind output" >&2; exit 1; }
if [ "$update" = 1 ]; then
  {
    echo "# Instructions (Ir) executed in callgrind_workload() of bench/callgrind_rollout.cpp"
    echo "# (valgrind --tool=callgrind --toggle-collect=callgrind_workload), recorded by"
    echo "# scripts/callgrind_check.sh --update with $(g++ --version | head -1), -march=x86-64-v3."
    echo "ir $ir"
  } >"$baseline"
  echo "callgrind_check: baseline updated: $ir instructions"
  exit 0
fi
[ -f "$baseline" ] || { echo "callgrind_check: no baseline $baseline (run with --update)" >&2; exit 1; }
base="$(awk '$1 == "ir" {print $2}' "$baseline")"
python3 - "$ir" "$base" "$threshold" <<'PY'
import sys
ir, base, threshold = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
change = ir / base - 1
print(f"callgrind_check: {ir} instructions, baseline {base} ({100 * change:+.2f} %, limit +{100 * threshold:.0f} %)")
if change > threshold:
    print("callgrind_check: FAIL, the fixed rollout workload executes more instructions than the baseline allows")
    sys.exit(1)
if change < -threshold:
    print("callgrind_check: faster than the baseline; record it with scripts/callgrind_check.sh BINARY --update")
PY
