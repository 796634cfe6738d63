#!/usr/bin/env bash
# In-process A/B timing of the rollout: two versions of the project's headers compiled into
# ONE binary (bench/ab_variant.cpp under two namespaces, bench/ab_baseline.cpp,
# bench/ab_driver.cpp), timed in turn round after round together with the straightforward
# scalar baseline. On a VM that switches between a fast and a slow state within seconds, whole
# processes run one after another (scripts/bench_ab.sh) can land in different states; sides
# that alternate every few milliseconds cannot. No CMake build: only the rollout is compiled (20 s to 2 min a side).
#
#   scripts/bench_ab_inprocess.sh [--base REV] [--new REV] [--patch-new FILE]
#                                 [--controllers LIST] [--paths LIST] [--rounds N]
#                                 [--repeat K] [--cpu N] [--allow-different] [--out FILE]
#
#   --base REV         the reference version (default: HEAD)
#   --new REV          the candidate (default: the working tree, uncommitted edits included)
#   --patch-new FILE   apply this patch to the candidate first (tests/perf/extra_derivative.patch
#                      adds a deliberate extra derivative evaluation per RK4 step)
#   --controllers LIST comma-separated, of smc, sta, fsmc (default smc,fsmc)
#   --paths LIST       scalar (one 40 s rollout), lanes (one 4-lane chunk), wide (one 16-lane
#                      AVX-512 chunk: skipped on a CPU without AVX-512); default scalar,lanes
#   --rounds N         rounds per comparison, 5..100000 (default 30); every round runs
#                      each controller's base, new and baseline once, in rotating order
#   --repeat K         run the comparisons K times (1..1000, default 1) from one compilation:
#                      a VM that changes state shows as repeats that disagree. Each repeat
#                      runs a fresh copy of the binary (a new file): byte-identical files ran
#                      the 16-lane FSMC kernel up to 45 % apart for half an hour at a time
#                      (README, "Later the same day"), so one file's luck shows as a disagreeing
#                      repeat instead of biasing them all
#   --cpu N            pin to this CPU with taskset (default: the last one)
#   --allow-different  a change meant to move results: do not fail on different objectives
#   --out FILE         also write the report there
#
# Both sides are compiled with the project's Release flags (-O3 -DNDEBUG from CMake's Release
# type; -march=x86-64-v3 -mno-fma -ffp-contract=off -fno-math-errno -falign-functions=64 as
# CMakeLists.txt sets them) plus the Eigen definitions each side's own CMakeLists.txt sets
# (AUVTUNE_EIGEN_DEFINITIONS). The base must be a version whose headers have
# rollout<double, C>, rollout_lanes<4, C> (rollout_lanes_wide<C> for wide) and
# closed_loop/registered_laws.hpp (2026-12 on).
#
# Exit 0: every comparison ran (or, for wide, was skipped) and computed the same objective bits;
# 1: some did not (or did not compile); 2: bad usage. Timings are reported, not judged:
# read the paired ratio's quartiles.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
caller="$PWD"  # relative --patch-new and --out paths are the caller's
cd "$root"
base=HEAD new="" patch="" controllers=smc,fsmc paths=scalar,lanes rounds=30 repeat=1 allow="" out=""
cpu=$(( $(nproc) - 1 ))
usage() { sed -n '2,41p' "$0" >&2; exit 2; }
fail_usage() { echo "bench_ab_inprocess: $1" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --base|--new|--patch-new|--controllers|--paths|--rounds|--repeat|--cpu|--out)
      [ $# -ge 2 ] || fail_usage "$1 needs a value" ;;&
    --base) base="$2"; shift 2 ;;
    --new) new="$2"; shift 2 ;;
    --patch-new) patch="$2"; [[ "$patch" = /* ]] || patch="$caller/$patch"; shift 2 ;;
    --controllers) controllers="$2"; shift 2 ;;
    --paths) paths="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --allow-different) allow=--allow-different; shift ;;
    --out) out="$2"; [[ "$out" = /* ]] || out="$caller/$out"; shift 2 ;;
    -h|--help) usage ;;
    *) fail_usage "unknown argument '$1'" ;;
  esac
done
[[ "$rounds" =~ ^[0-9]+$ ]] && [ "$rounds" -ge 5 ] && [ "$rounds" -le 100000 ] ||
  fail_usage "--rounds must be an integer in 5..100000, got '$rounds'"
[[ "$repeat" =~ ^[0-9]+$ ]] && [ "$repeat" -ge 1 ] && [ "$repeat" -le 1000 ] ||
  fail_usage "--repeat must be an integer in 1..1000, got '$repeat'"
[[ "$cpu" =~ ^[0-9]+$ ]] && [ "$cpu" -lt "$(nproc)" ] ||
  fail_usage "--cpu must be a CPU number below $(nproc), got '$cpu'"
IFS=, read -r -a controller_list <<< "$controllers"
IFS=, read -r -a path_list <<< "$paths"
[ ${#controller_list[@]} -gt 0 ] || fail_usage "--controllers is empty"
[ ${#path_list[@]} -gt 0 ] || fail_usage "--paths is empty"
for c in "${controller_list[@]}"; do
  case "$c" in smc|sta|fsmc) ;; *) fail_usage "--controllers: '$c' is not one of smc, sta, fsmc" ;; esac
done
for p in "${path_list[@]}"; do
  case "$p" in scalar|lanes|wide) ;; *) fail_usage "--paths: '$p' is not one of scalar, lanes, wide" ;; esac
done
[ -z "$patch" ] || [ -f "$patch" ] || fail_usage "--patch-new: no file '$patch'"
if [ -n "$out" ] && { [ ! -d "$(dirname "$out")" ] || [ ! -w "$(dirname "$out")" ]; }; then
  fail_usage "--out: the folder of '$out' does not exist or is not writable"
fi
base_sha="$(git rev-parse --verify -q "$base^{commit}")" || fail_usage "--base: unknown revision '$base'"
if [ -n "$new" ]; then
  new_sha="$(git rev-parse --verify -q "$new^{commit}")" || fail_usage "--new: unknown revision '$new'"
fi
command -v taskset >/dev/null 2>&1 || fail_usage "taskset is missing (apt-get install util-linux)"

work="$(mktemp -d "${TMPDIR:-/tmp}/auvtune-ab-inprocess.XXXXXX")"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/base" "$work/new"
git archive "$base_sha" | tar -x -C "$work/base"
if [ -n "$new" ]; then
  git archive "$new_sha" | tar -x -C "$work/new"
  new_label="$(git rev-parse --short "$new_sha")"
else  # the working tree's headers and CMakeLists.txt as they are now, untracked ones included
  { git ls-files -z -- CMakeLists.txt '*.hpp' '*.h'; git ls-files --others --exclude-standard -z -- '*.hpp' '*.h'; } |
    xargs -0 -r sh -c 'for f; do [ -f "$f" ] && cp --parents "$f" "$0"; done' "$work/new"
  new_label="the working tree"
fi
[ -z "$patch" ] || (cd "$work/new" && git apply "$patch") || fail_usage "--patch-new: $patch does not apply"

flags=(-std=c++20 -O3 -DNDEBUG -march=x86-64-v3 -mno-fma -ffp-contract=off -fno-math-errno -falign-functions=64
       -I /usr/include/eigen3)
# The definitions a side's CMakeLists.txt gives every target (none before they existed).
eigen_definitions() {
  sed -n 's/^set(AUVTUNE_EIGEN_DEFINITIONS \(.*\))$/\1/p' "$1/CMakeLists.txt" | tr ' ' '\n' | sed '/^$/d;s/^/-D/'
}
# Only the controllers and paths asked for are compiled (bench/ab_variant.cpp).
mask=0 with_lanes=0 with_wide=0
for c in "${controller_list[@]}"; do
  case "$c" in smc) mask=$((mask | 1)) ;; sta) mask=$((mask | 2)) ;; fsmc) mask=$((mask | 4)) ;; esac
done
for p in "${path_list[@]}"; do
  [ "$p" = lanes ] && with_lanes=1
  [ "$p" = wide ] && with_wide=1
done
compile_side() {  # compile_side LABEL
  local tree="$work/$1"
  mapfile -t defs < <(eigen_definitions "$tree")
  g++ "${flags[@]}" "${defs[@]}" -I "$tree" -DAB_NAMESPACE="auvtune_ab_$1" -DAB_SCALAR="ab_$1_scalar" \
      -DAB_CHUNK="ab_$1_chunk" -DAB_CONTROLLERS="$mask" -DAB_WITH_LANES="$with_lanes" -DAB_WITH_WIDE="$with_wide" \
      -c "$root/bench/ab_variant.cpp" -o "$work/$1.o"
}
sides="base $(git rev-parse --short "$base_sha") vs new $new_label${patch:+ + $(basename "$patch")}"
echo "bench_ab_inprocess: compiling $sides" >&2
compile_side base & pid_base=$!
compile_side new & pid_new=$!
ok=1
wait "$pid_base" || { echo "bench_ab_inprocess: the base does not compile with bench/ab_variant.cpp" >&2; ok=0; }
wait "$pid_new" || { echo "bench_ab_inprocess: the candidate does not compile with bench/ab_variant.cpp" >&2; ok=0; }
[ "$ok" = 1 ] || exit 1
mapfile -t new_defs < <(eigen_definitions "$work/new")
g++ "${flags[@]}" "${new_defs[@]}" -I "$work/new" -c "$root/bench/ab_driver.cpp" -o "$work/driver.o"
g++ "${flags[@]}" "${new_defs[@]}" -I "$work/new" -c "$root/bench/ab_baseline.cpp" -o "$work/baseline.o"
g++ "$work/driver.o" "$work/baseline.o" "$work/base.o" "$work/new.o" -o "$work/ab_driver"

status=0
report="$sides; CPU $cpu; load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "$report"
for ((k = 1; k <= repeat; k++)); do
  for p in "${path_list[@]}"; do
    set +e
    rm -f "$work/ab_driver.run" && cp "$work/ab_driver" "$work/ab_driver.run"  # a new file each time
    part="$(taskset -c "$cpu" "$work/ab_driver.run" --controllers "$controllers" --path "$p" --rounds "$rounds" $allow)"
    rc=$?
    set -e
    [ "$rc" = 0 ] || [ "$rc" = 3 ] || status=1  # 3: the wide path skipped, no AVX-512
    [ "$repeat" = 1 ] || part="repeat $k of $repeat, $(date -u +%H:%M:%S) UTC: $part"
    echo "$part"  # as each comparison ends: a long --repeat shows its progress
    report="$report"$'\n'"$part"
  done
done
if [ -n "$out" ]; then  # whole or not at all
  printf '%s\n' "$report" > "$out.tmp.$$" && mv -f "$out.tmp.$$" "$out"
fi
exit "$status"
