#!/usr/bin/env bash
# scripts/fresh_copy.bash: each auvtune_copy call gives a new copy of build/auvtune, byte-identical, in its own
# directory whose parent is build/; the copy finds the data folder and the pagmo plugin (its
# run equals the original's); remove_fresh_copies removes this shell's copies and nothing
# else; AUVTUNE_BIN is passed through without a copy. Then bench/early_abandoning.sh end to
# end: a missing AUVTUNE_BIN or REPEATS=0 is exit 2 naming it; a small run of 2 repeats prints
# its line of medians and leaves no copy.
# Usage: tests/fresh_copy_test.sh SOURCE_DIR AUVTUNE_BINARY
set -uo pipefail
root="${1:?usage: $0 SOURCE_DIR AUVTUNE_BINARY}"
binary="${2:?usage: $0 SOURCE_DIR AUVTUNE_BINARY}"
failures=0
ok() { echo "ok   $1"; }
fail() { echo "FAIL $1"; failures=$((failures + 1)); }
expect() {  # NAME COMMAND...: the command must succeed
  local name="$1"
  shift
  if "$@"; then ok "$name"; else fail "$name"; fi
}

# The helper takes build/ relative to the current directory: a scratch directory whose build
# is the real build directory (a symbolic link), so the copies land beside the real binary.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
build_dir="$(cd "$(dirname "$binary")" && pwd -P)"
ln -s "$build_dir" "$work/build"
cd "$work"
unset AUVTUNE_BIN
# shellcheck source=../scripts/fresh_copy.bash
source "$root/scripts/fresh_copy.bash"
copies() { ls -a build | grep '^\.bench-copies\.' | sort; }  # other tests may write to build/ meanwhile
before="$(copies)"

first="$(auvtune_copy)"
second="$(auvtune_copy)"
case "$first" in
  build/.bench-copies.$$.*/auvtune) ok "the copy is build/.bench-copies.<pid>.*/auvtune" ;;
  *) fail "the copy is build/.bench-copies.<pid>.*/auvtune (got '$first')" ;;
esac
expect "each call makes a new copy" test "$first" != "$second" -a "$(dirname "$first")" != "$(dirname "$second")"
expect "the copy is byte-identical" cmp -s build/auvtune "$first"
expect "the copy is executable" test -x "$first"

# The copy finds the data folder (problems reads the suites) and the pagmo plugin (a pagmo
# tuner), and makes the original's run.
if "$first" problems > "$work/problems.txt" 2>&1 && grep -q "paper/smc" "$work/problems.txt"; then
  ok "the copy finds the data folder"
else
  fail "the copy finds the data folder: $(head -2 "$work/problems.txt")"
fi
run_pagmo() {  # BINARY OUT: a 20-evaluation pagmo run's best cost
  "$1" tune --controller smc --tuner pagmo:sade --budget 20 --seed 3 --quiet --json --out "$2" > "$2.json" 2> "$2.err" &&
    python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["best_cost"])' "$2.json"
}
original_cost="$(run_pagmo build/auvtune "$work/original")"
copy_cost="$(run_pagmo "$first" "$work/copy")"
if [ -n "$original_cost" ] && [ "$original_cost" = "$copy_cost" ]; then
  ok "the copy loads the pagmo plugin and makes the original's run ($copy_cost)"
else
  fail "the copy loads the pagmo plugin and makes the original's run ('$original_cost' vs '$copy_cost': $(tail -1 "$work/copy.err"))"
fi

remove_fresh_copies
expect "remove_fresh_copies removes the copies" test ! -e "$first" -a ! -e "$second"
expect "and leaves the set of copies as it was before" test "$(copies)" = "$before"

expect "AUVTUNE_BIN passes through without a copy" \
  test "$(AUVTUNE_BIN=/opt/other/auvtune auvtune_copy)" = /opt/other/auvtune -a "$(copies)" = "$before"

# bench/early_abandoning.sh, run from the source tree: its build/ must be the binary's.
if [ "$(cd "$root/build" 2>/dev/null && pwd -P)" = "$build_dir" ]; then
  refused() {  # NAME PATTERN VAR=VALUE: early_abandoning.sh with VAR=VALUE exits 2 naming it
    local output status
    output="$(env "$3" bash "$root/bench/early_abandoning.sh" 50 2>&1)"
    status=$?
    if [ "$status" = 2 ] && printf '%s\n' "$output" | grep -qF "$2"; then
      ok "early_abandoning.sh: $1 is exit 2 naming it"
    else
      fail "early_abandoning.sh: $1 is exit 2 naming it (exit $status: $output)"
    fi
  }
  refused "a missing AUVTUNE_BIN" "no no/such/auvtune" AUVTUNE_BIN=no/such/auvtune
  refused "REPEATS=0" "REPEATS must be an integer in 1..99, got '0'" REPEATS=0
  copies_before="$(copies)"
  output="$(REPEATS=2 bash "$root/bench/early_abandoning.sh" 64 random_search smc 2>&1)"
  status=$?
  copies_after="$(copies)"
  if [ "$status" = 0 ] && printf '%s\n' "$output" | grep -q "medians of 2 runs" &&
     printf '%s\n' "$output" | grep -Eq '^smc +[0-9.]+ / +[0-9.]+'; then
    ok "early_abandoning.sh runs"
  else
    fail "early_abandoning.sh runs (exit $status: $output)"
  fi
  expect "early_abandoning.sh leaves no copy behind" test "$copies_after" = "$copies_before"
else
  echo "skip early_abandoning.sh: $root/build is not the binary's build directory"
fi

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all checks passed"
