#!/usr/bin/env python3
"""scripts/reference_plot.py: the plotted table holds every row of the suites' reference
files (the problem as defined: no overrides) with its value and status, read here from the
files themselves; the PNG is written; an unknown suite or a non-empty --out exits 2 and
writes nothing.

    reference_plot_test.py SOURCE_DIR"""
import csv
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
script = os.path.join(root, "scripts", "reference_plot.py")
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "plot")
    p = subprocess.run([sys.executable, script, "paper", "robust", "--out", out], capture_output=True, text=True)
    check(p.returncode == 0, f"exit {p.returncode}: {p.stderr}")
    if p.returncode == 0:
        with open(os.path.join(out, "f_ref_by_instance.csv"), newline="") as f:
            got = {(r["suite"], r["family"], r["instance"]): (r["f_ref"], r["status"]) for r in csv.DictReader(f)}
        want = {}
        for suite in ("paper", "robust"):
            with open(os.path.join(root, "suites", suite + "_reference.csv"), newline="") as f:
                for r in csv.DictReader(line for line in f if not line.startswith("#")):
                    if not r["overrides"]:
                        want[(suite, r["problem"].split("/")[1], r["instance"])] = (repr(float(r["f_ref"])), r["status"])
        check(got == want, f"plotted table differs from the reference files: {set(got) ^ set(want)}")
        check(os.path.getsize(os.path.join(out, "f_ref_by_instance.png")) > 10000, "no PNG")
        check(not [x for x in os.listdir(out) if ".tmp." in x], f"temporary files left: {os.listdir(out)}")
        check("paper: lowest f_ref on" in p.stdout, f"no per-suite summary line: {p.stdout}")
    for args, says in ((["no_such_suite", "--out", os.path.join(d, "bad")], "no_such_suite"),
                       (["paper", "--out", out], "not empty")):
        p = subprocess.run([sys.executable, script, *args], capture_output=True, text=True)
        check(p.returncode == 2 and says in p.stderr, f"{args}: exit {p.returncode}: {p.stderr}")
    check(not os.path.exists(os.path.join(d, "bad")), "an unknown suite left a directory")

for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
