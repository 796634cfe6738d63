#!/usr/bin/env python3
"""The committed reference values f_ref of suites, drawn per instance: one panel per suite,
one line per controller family, f_ref (log scale) against the instance; a provisional row
(its pair's CRS2 run not made yet) is an open marker, a final one a filled marker. Also
writes the plotted values as f_ref_by_instance.csv and a line per suite naming, for every
instance where all families have a row, which family has the lowest f_ref.

    scripts/reference_plot.py [SUITE ...] [--out DIR]

SUITE defaults to paper, realistic and realistic_effort (robust has 3 instances); DIR to a new
runs/reference-plot-<UTC time>. Files are written under temporary names and renamed at the
end; bad input (an unknown suite, a malformed reference file, an existing non-empty DIR)
exits 2 with a message and writes nothing. Needs gnuplot (pngcairo)."""
import argparse
import collections
import csv
import datetime
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FAMILIES = ["smc", "sta", "fsmc", "pid"]
HEADER = ["problem", "instance", "overrides", "f_ref", "tuner", "budget", "seed", "date", "status"]


class BadInput(Exception):
    pass


def read_suite(suite):
    path = os.path.join(ROOT, "suites", suite + "_reference.csv")
    if not os.path.isfile(os.path.join(ROOT, "suites", suite + ".toml")):
        known = sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, "suites")) if f.endswith(".toml"))
        raise BadInput(f"unknown suite '{suite}'; known: {', '.join(known)}")
    if not os.path.isfile(path):
        raise BadInput(f"suite '{suite}' has no reference file {os.path.relpath(path, ROOT)}")
    values = {}
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    for n, r in enumerate(csv.DictReader(lines), start=2):
        if set(HEADER) - set(r) or any(r[h] is None for h in HEADER):
            raise BadInput(f"{os.path.relpath(path, ROOT)}: row {n} lacks a column of {','.join(HEADER)}")
        if r["overrides"]:
            continue  # a value for a tournament with --set/--horizon: not the problem as defined
        try:
            family = r["problem"].split("/")[1]
            values[(family, int(r["instance"]))] = (float(r["f_ref"]), r["status"])
        except (IndexError, ValueError) as e:
            raise BadInput(f"{os.path.relpath(path, ROOT)}: row {n}: {e}")
    return values


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suites", nargs="*", default=["paper", "realistic", "realistic_effort"])
    ap.add_argument("--out")
    a = ap.parse_args()
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    out = os.path.abspath(a.out) if a.out else os.path.join(ROOT, "runs", f"reference-plot-{stamp}-{os.getpid()}")
    if os.path.isdir(out) and os.listdir(out):
        raise BadInput(f"--out '{out}' is not empty")
    data = {s: read_suite(s) for s in a.suites}
    os.makedirs(out, exist_ok=True)
    tmp = f".tmp.{os.getpid()}"
    csv_path, png_path, gp_path = (os.path.join(out, "f_ref_by_instance" + e) for e in (".csv", ".png", ".gp"))
    with open(csv_path + tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["suite", "family", "instance", "f_ref", "status"])
        for s in a.suites:
            for (family, k), (v, status) in sorted(data[s].items(), key=lambda x: (FAMILIES.index(x[0][0])
                                                                                 if x[0][0] in FAMILIES else 9, x[0][1])):
                w.writerow([s, family, k, repr(v), status])
    # One panel per suite; per family two series (final filled, provisional open), joined by a line.
    gp = [f"set terminal pngcairo size {560 * len(a.suites)},480 font 'Sans,10'",
          f"set output 'f_ref_by_instance.png{tmp}'", "set datafile separator ','", "set termoption noenhanced",
          f"set multiplot layout 1,{len(a.suites)} title 'Reference values f_ref per instance "
          "(filled: final; open: provisional, a CRS2 run at 5000 not made yet)'",
          "set logscale y", "set grid", "set xlabel 'instance'", "set ylabel 'f_ref (objective, log scale)'",
          "set key top left", "set xtics 1"]
    colours = {"smc": "#1f77b4", "sta": "#d62728", "fsmc": "#2ca02c", "pid": "#9467bd"}
    data_name = os.path.basename(csv_path) + tmp
    for s in a.suites:
        last = max([k for (_, k) in data[s]] or [1])
        gp.append(f"set title '{s}'")
        gp.append(f"set xrange [0.5:{last + 0.5}]")
        plots = []
        for fam in FAMILIES:
            sel = f"(strcol(1) eq '{s}' && strcol(2) eq '{fam}'"
            c = colours[fam]
            plots.append(f"'{data_name}' using 3:({sel}) ? $4 : 1/0) with lines lc rgb '{c}' title '{fam}'")
            plots.append(f"'' using 3:({sel} && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '{c}' notitle")
            plots.append(f"'' using 3:({sel} && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '{c}' notitle")
        gp.append("plot " + ", \\\n     ".join(plots))
    gp.append("unset multiplot")
    with open(gp_path + tmp, "w") as f:
        f.write("\n".join(gp) + "\n")
    try:
        r = subprocess.run(["gnuplot", os.path.basename(gp_path) + tmp], cwd=out, capture_output=True, text=True)
    except OSError as e:
        r = None
        err = str(e)
    if r is None or r.returncode != 0 or not os.path.exists(png_path + tmp):
        for p in (csv_path, png_path, gp_path):
            if os.path.exists(p + tmp):
                os.remove(p + tmp)
        print("reference_plot.py: gnuplot failed: " + (r.stderr if r else err), file=sys.stderr)
        sys.exit(1)
    # The .gp names the temporary files it was run with; the kept one names the final ones.
    with open(gp_path + tmp) as f:
        script = f.read().replace("f_ref_by_instance.png" + tmp, "f_ref_by_instance.png").replace(data_name, "f_ref_by_instance.csv")
    with open(gp_path + tmp, "w") as f:
        f.write(script)
    for p in (csv_path, png_path, gp_path):
        os.replace(p + tmp, p)
    for s in a.suites:
        by = collections.defaultdict(dict)
        for (fam, k), (v, _) in data[s].items():
            by[k][fam] = v
        full = [k for k in sorted(by) if all(f in by[k] for f in FAMILIES)]
        lowest = collections.Counter(min(by[k], key=by[k].get) for k in full)
        text = ", ".join(f"{f} {lowest[f]}" for f in FAMILIES)
        print(f"{s}: lowest f_ref on {len(full)} instance(s) with every family: {text}")
    print("wrote " + os.path.relpath(png_path))


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print("reference_plot.py: " + str(e), file=sys.stderr)
        sys.exit(2)
