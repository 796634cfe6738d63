# Sourced (from the repository root) by every script that times a binary of build/:
# scripts/bench.sh and scripts/bench_compare.sh (the benchmark binaries), and
# bench/tournament_timing.sh, bench/early_abandoning.sh and bench/compare_broker.sh (auvtune).
#
#   fresh_copy NAME       prints the path of a new copy of build/NAME, in its own
#                         build/.bench-copies.<pid>.XXXXXX/ whose parent is build/, so that the
#                         copy finds build/share and the pagmo plugin as build/NAME does
#   auvtune_copy          the binary one timed auvtune run should use: $AUVTUNE_BIN as given if
#                         set, else fresh_copy auvtune
#   require_auvtune WHO   exit 2 (naming the binary, WHO: ...) if that binary is not executable
#   remove_fresh_copies   removes this shell's copies; call it from the script's EXIT trap
#
# Why a copy per run: byte-identical binary files ran the 16-lane FSMC kernel at different
# speeds, each for minutes; the speed follows the physical pages the code lands on (README,
# "The file effect reaches `auvtune` too" under "Benchmarks"). On 2026-12-25 a freshly linked
# build/auvtune ran the paper's PSO for FSMC in 3.41 s, three times, while copies of it, run
# in turn with it, took 2.75–2.76 s. A run from its own copy is an independent draw, where
# every run from one file would share that file's luck. It is not a cure (one copy in ten ran
# that PSO in 3.94 s), so a figure should be a median of several.

fresh_copy() {
  local dir
  dir="$(mktemp -d "build/.bench-copies.$$.XXXXXX")"
  cp "build/$1" "$dir/$1"
  printf '%s\n' "$dir/$1"
}

auvtune_copy() {
  if [ -n "${AUVTUNE_BIN:-}" ]; then
    printf '%s\n' "$AUVTUNE_BIN"
  else
    fresh_copy auvtune
  fi
}

require_auvtune() {
  local bin="${AUVTUNE_BIN:-build/auvtune}"
  [ -x "$bin" ] || { echo "$1: no $bin (run scripts/setup.sh)" >&2; exit 2; }
}

remove_fresh_copies() {
  rm -rf build/.bench-copies."$$".*
}
