#!/usr/bin/env bash
# A/B performance check that a shared, noisy machine cannot fool: builds the benchmark
# binary of two versions side by side and times them in ONE sitting, interleaved (A B,
# B A, A B, ... so drift in the machine's load hits both sides alike), then compares the
# per-benchmark samples with a Mann–Whitney U test (scripts/bench_ab_compare.py).
#
#   scripts/bench_ab.sh [--base REV] [--new REV] [--patch-new FILE] [--bench NAME]
#                       [--filter REGEX] [--reps N] [--threshold F] [--alpha P] [--out FILE]
#
#   --base REV       the reference version (default: HEAD)
#   --new REV        the candidate (default: the working tree as it is, uncommitted edits
#                    included, copied into the candidate worktree)
#   --patch-new FILE apply this patch to the candidate before building (for a deliberate
#                    regression: tests/perf/extra_derivative.patch)
#   --bench NAME     benchmark binary (default rollout_benchmark)
#   --filter REGEX   --benchmark_filter (default: the scalar and batched SMC/FSMC rollouts)
#   --reps N         interleaved repetitions per side, >= 9 (default 11)
#   --threshold F    a change smaller than this fraction of the base median is never
#                    significant (default 0.03)
#   --alpha P        U test level (default 0.01)
#   --out FILE       also write the report there (plain text, no colour codes)
#
# Exit 0: no significant slowdown; 1: at least one; 2: bad usage. Each version is built in
# its own git worktree under ${AUVTUNE_AB_DIR:-${TMPDIR:-/tmp}/auvtune-ab} (kept, so a
# second comparison reuses the builds; ccache shares the compilations).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
base=HEAD new="" patch="" bench=rollout_benchmark
filter='BM_RolloutDouble/(smc|fsmc)$|BM_Population/(smc|fsmc)/threads:1/real_time$'
reps=11 threshold=0.03 alpha=0.01 out=""
usage() { sed -n '2,22p' "$0" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --base) base="$2"; shift 2 ;;
    --new) new="$2"; shift 2 ;;
    --patch-new) patch="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift 2 ;;
    --bench) bench="$2"; shift 2 ;;
    --filter) filter="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --threshold) threshold="$2"; shift 2 ;;
    --alpha) alpha="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "bench_ab: unknown argument '$1'" >&2; usage ;;
  esac
done
[[ "$reps" =~ ^[0-9]+$ ]] && [ "$reps" -ge 9 ] || { echo "bench_ab: --reps must be an integer >= 9, got '$reps'" >&2; exit 2; }
[ -z "$patch" ] || [ -f "$patch" ] || { echo "bench_ab: --patch-new: no file '$patch'" >&2; exit 2; }
py=/usr/bin/python3
"$py" -c "import scipy" 2>/dev/null || { echo "bench_ab: $py lacks scipy (apt-get install python3-scipy)" >&2; exit 2; }
base_sha="$(git rev-parse --verify -q "$base^{commit}")" || { echo "bench_ab: --base: unknown revision '$base'" >&2; exit 2; }
if [ -n "$new" ]; then
  new_sha="$(git rev-parse --verify -q "$new^{commit}")" || { echo "bench_ab: --new: unknown revision '$new'" >&2; exit 2; }
fi
work="${AUVTUNE_AB_DIR:-${TMPDIR:-/tmp}/auvtune-ab}"
# Both trees compile under one base directory, so ccache serves the second build of an
# unchanged file from the first.
export CCACHE_BASEDIR="$work"
mkdir -p "$work"

# build_side LABEL SHA [copy-working-tree] [patch] -> prints the binary's path
build_side() {
  local label="$1" sha="$2" copy="$3" patchfile="$4"
  local tree="$work/$label"
  if [ -d "$tree" ]; then git worktree remove --force "$tree" >/dev/null 2>&1 || rm -rf "$tree"; fi
  git worktree prune
  git worktree add --detach -q "$tree" "$sha"
  if [ "$copy" = 1 ]; then  # the working tree's edits (tracked files, and untracked ones not ignored)
    git diff HEAD --binary | (cd "$tree" && git apply --allow-empty --whitespace=nowarn)
    git ls-files --others --exclude-standard -z | xargs -0 -r -I{} cp --parents {} "$tree/"
  fi
  [ -z "$patchfile" ] || (cd "$tree" && git apply "$patchfile")
  local launcher=()
  command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DAUVTUNE_BUILD_TESTS=OFF \
        -DAUVTUNE_WITH_MPI=OFF "${launcher[@]}" >/dev/null
  cmake --build "$tree/build" -j"$(nproc)" --target "$bench" >&2
  echo "$tree/build/$bench"
}
echo "bench_ab: building base $(git rev-parse --short "$base_sha")" >&2
bin_a="$(build_side base "$base_sha" 0 "")"
if [ -n "$new" ]; then
  echo "bench_ab: building new $(git rev-parse --short "$new_sha")${patch:+ + $(basename "$patch")}" >&2
  bin_b="$(build_side new "$new_sha" 0 "$patch")"
else
  echo "bench_ab: building new = the working tree${patch:+ + $(basename "$patch")}" >&2
  bin_b="$(build_side new "$(git rev-parse HEAD)" 1 "$patch")"
fi

samples="$(mktemp -d)"
trap 'rm -rf "$samples"' EXIT
run_one() {  # run_one SIDE BINARY REP
  "$2" --benchmark_filter="$filter" --benchmark_repetitions=1 --benchmark_color=false \
       --benchmark_out="$samples/$1-$3.json" --benchmark_out_format=json >/dev/null
}
for ((i = 1; i <= reps; i++)); do
  [ -t 2 ] && printf '\rbench_ab: repetition %d of %d' "$i" "$reps" >&2
  if ((i % 2)); then run_one a "$bin_a" "$i"; run_one b "$bin_b" "$i"
  else run_one b "$bin_b" "$i"; run_one a "$bin_a" "$i"; fi
done
[ -t 2 ] && printf '\n' >&2
if [ -n "$new" ]; then new_label="$(git rev-parse --short "$new_sha")"; else new_label="the working tree"; fi
header="base $(git rev-parse --short "$base_sha") vs new $new_label${patch:+ + $(basename "$patch")}; $reps interleaved repetitions; load $(cut -d' ' -f1-3 /proc/loadavg)"
set +e
report="$("$py" "$root/scripts/bench_ab_compare.py" --header "$header" --threshold "$threshold" --alpha "$alpha" "$samples")"
status=$?
set -e
echo "$report"
[ -z "$out" ] || printf '%s\n' "$report" > "$out"
exit "$status"
