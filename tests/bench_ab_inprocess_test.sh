#!/usr/bin/env bash
# scripts/bench_ab_inprocess.sh end to end: bad usage is exit 2 naming the value; two copies
# of one version report the same objective bits (exit 0) with a timing table and the
# baseline, on the 16-lane path too where the CPU has AVX-512 (skipped elsewhere); a
# candidate whose rollout computes other bits (tests/perf/changed_objective.patch) is
# reported DIFFERENT, exit 1. Skipped (77) outside a git checkout.
# Usage: tests/bench_ab_inprocess_test.sh SOURCE_DIR
set -uo pipefail
root="${1:?usage: $0 SOURCE_DIR}"
script="$root/scripts/bench_ab_inprocess.sh"
git -C "$root" rev-parse --verify -q HEAD >/dev/null || { echo "not a git checkout: skipped"; exit 77; }
failures=0
check() {  # check NAME EXPECTED_STATUS PATTERN -- ARGS...
  local name="$1" want="$2" pattern="$3"
  shift 4
  local output status
  output="$("$script" "$@" 2>&1)"
  status=$?
  if [ "$status" != "$want" ]; then
    echo "FAIL $name: exit $status, expected $want"; printf '%s\n' "$output" | tail -20; failures=$((failures + 1))
  elif ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
    echo "FAIL $name: output lacks /$pattern/"; printf '%s\n' "$output" | tail -20; failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
  last_output="$output"
}
check "rounds 0" 2 "--rounds must be an integer in 5\.\.100000, got '0'" -- --rounds 0
check "unknown controller" 2 "'pid' is not one of smc, sta, fsmc" -- --controllers smc,pid
check "unknown path" 2 "'wider' is not one of scalar, lanes, wide" -- --paths wider
check "unknown revision" 2 "unknown revision 'no-such-revision'" -- --base no-such-revision
check "repeat 0" 2 "--repeat must be an integer in 1\.\.1000, got '0'" -- --repeat 0
check "out folder missing" 2 "--out: the folder of '/nonexistent/report.txt' does not exist" -- \
  --out /nonexistent/report.txt
check "missing patch" 2 "no file '/nonexistent.patch'" -- --patch-new /nonexistent.patch

check "same version" 0 "in-process A/B, lanes path" -- --base HEAD --new HEAD --controllers smc \
  --paths scalar,lanes,wide --rounds 5
# The wide path runs where the CPU has AVX-512 and says it is skipped elsewhere.
want_same=2
printf '%s\n' "$last_output" | grep -q "wide path: skipped, this CPU has no AVX-512" || want_same=3
same_lines=$(printf '%s\n' "$last_output" | grep -c ": the same bits$")
baseline_rows=$(printf '%s\n' "$last_output" | grep -Ec "^  baseline +[0-9.]+ +[0-9.]+ +[0-9.]+ +1\.000$")
if [ "$same_lines" != "$want_same" ] || [ "$baseline_rows" != 1 ]; then
  echo "FAIL same version: $same_lines 'the same bits' lines (want $want_same), $baseline_rows baseline rows (want 1)"
  printf '%s\n' "$last_output"; failures=$((failures + 1))
fi

check "changed objective" 1 "objective: base [0-9.e+-]+, new [0-9.e+-]+: DIFFERENT" -- --base HEAD --new HEAD \
  --patch-new "$root/tests/perf/changed_objective.patch" --controllers smc --paths scalar --rounds 5

[ "$failures" = 0 ] && echo "all passed" || echo "$failures failed"
[ "$failures" = 0 ]
