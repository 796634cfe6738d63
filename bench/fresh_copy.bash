# Sourced (from the repository root) by the bench/ scripts that time build/auvtune:
# tournament_timing.sh, early_abandoning.sh and compare_broker.sh.
#
# auvtune_copy prints the binary one timed run should use: a new copy of build/auvtune in its
# own build/.bench-copies.<pid>.XXXXXX/, whose parent is build/, so that the copy finds
# build/share and the pagmo plugin as build/auvtune does. With AUVTUNE_BIN set it prints that
# binary instead, as given. remove_auvtune_copies removes this shell's copies; call it from
# the script's EXIT trap.
#
# Why a copy per run: byte-identical binary files ran the 16-lane FSMC kernel at different
# speeds, each for minutes (README, "Later the same day" under "Benchmarks"). On 2026-12-25
# a freshly linked build/auvtune ran the paper's PSO for FSMC in 3.41 s, three times, while
# copies of it, run in turn with it, took 2.75–2.76 s. A run from its own copy is an
# independent draw, where every run from one file would share that file's luck. It is not a
# cure (one copy in ten ran that PSO in 3.94 s), so a figure should be a median of several.

auvtune_copy() {
  if [ -n "${AUVTUNE_BIN:-}" ]; then
    printf '%s\n' "$AUVTUNE_BIN"
    return
  fi
  local dir
  dir="$(mktemp -d "build/.bench-copies.$$.XXXXXX")"
  cp build/auvtune "$dir/auvtune"
  printf '%s\n' "$dir/auvtune"
}

remove_auvtune_copies() {
  rm -rf build/.bench-copies."$$".*
}
