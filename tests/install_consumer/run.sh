#!/usr/bin/env bash
# Installs the build tree into a fresh prefix, builds the consumer project against it with
# find_package(auvtune), runs it from outside both trees, and checks that every family's
# ITAE sum equals what the installed `auvtune simulate` prints for the same θ, and that the
# installed CLI runs a pagmo tuner (its plugin found in the prefix). With a Python
# interpreter and the module's install folder (relative to the prefix) as arguments 3 and 4,
# also imports the installed Python module with only PYTHONPATH set (no AUVTUNE_DATA_DIR)
# and checks its objective against the installed CLI's.
set -euo pipefail
build="$1"; src="$2"; python="${3:-}"; pydir="${4:-}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j2 >/dev/null
cd "$work"
export AUVTUNE_DATA_DIR="$work/prefix/share/auvtune"  # the consumer lives outside the prefix
out="$("$work/build/consumer")"
echo "$out"
[ "$(echo "$out" | wc -l)" -ge 4 ] || { echo "consumer printed fewer than 4 families" >&2; exit 1; }
while read -r family value; do
  want="$(env -u AUVTUNE_DATA_DIR "$work/prefix/bin/auvtune" simulate --controller "$family" --params centre --set horizon=2 --json |
          python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["objective"]))')"
  python3 - "$family" "$value" "$want" <<'PY'
import sys
family, got, want = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
if got != want:
    sys.exit(f"{family}: consumer {got!r} != installed CLI {want!r}")
print(f"{family}: consumer == installed CLI ({got!r})")
PY
done <<< "$out"
# The installed CLI finds the installed pagmo plugin (<prefix>/<libdir>/auvtune) from its own folder.
env -u AUVTUNE_DATA_DIR -u AUVTUNE_PAGMO_PLUGIN "$work/prefix/bin/auvtune" tune --controller smc --tuner pagmo:de \
  --budget 20 --threads 1 --set horizon=1 --out "$work/de" >/dev/null
[ -f "$work/de/summary.json" ] || { echo "the installed CLI wrote no pagmo:de run" >&2; exit 1; }
echo "pagmo:de: the installed CLI loaded the installed plugin"
if [ -n "$python" ]; then
  want="$(env -u AUVTUNE_DATA_DIR "$work/prefix/bin/auvtune" simulate --problem paper/smc --params centre --set horizon=2 --json |
          python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["objective"]))')"
  env -u AUVTUNE_DATA_DIR PYTHONPATH="$work/prefix/$pydir" "$python" - "$want" "$work/prefix/$pydir" <<'PY'
import pathlib, sys
import auvtune
want, folder = float(sys.argv[1]), pathlib.Path(sys.argv[2]).resolve()
assert pathlib.Path(auvtune.__file__).resolve().parent == folder, f"imported {auvtune.__file__}, not the installed module"
p = auvtune.Problem("paper/smc", horizon=2)
got = p((p.lower_bounds + p.upper_bounds) / 2)
if got != want:
    sys.exit(f"installed Python module {got!r} != installed CLI {want!r}")
print(f"python: installed module == installed CLI ({got!r}), from {auvtune.__file__}")
PY
fi
