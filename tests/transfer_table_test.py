#!/usr/bin/env python3
"""scripts/transfer_table.py against the committed realistic tournament: each family's row
for its own best run gives, re-simulated, that run's recorded best_cost on its own suite bit
for bit (repr); the paper's printed sets appear for SMC and STA only; a directory without a
tournament is refused with exit 2 and no file written.

    transfer_table_test.py AUVTUNE_BINARY SOURCE_DIR"""
import csv
import json
import os
import subprocess
import sys
import tempfile

binary, root = sys.argv[1], sys.argv[2]
script = os.path.join(root, "scripts", "transfer_table.py")
env = dict(os.environ, AUVTUNE=binary)
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)


results = os.path.join(root, "results", "suite_realistic")
with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "t.csv")
    p = subprocess.run([sys.executable, script, results, "--out", out], capture_output=True, text=True, env=env, cwd=root)
    check(p.returncode == 0, f"exit {p.returncode}: {p.stderr}")
    if p.returncode == 0:
        with open(out, newline="") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(results, "tables", "suite_peak_force.csv"), newline="") as f:
            best = {r["problem"].split("/")[1]: r for r in csv.DictReader(f)}
        for family, b in best.items():
            own = [r for r in rows if r["family"] == family and r["theta"].startswith("realistic best validated")]
            check(len(own) == 1, f"{family}: {len(own)} rows for its own best run")
            if not own:
                continue
            summary = os.path.join(results, "problems", f"realistic_{family}", "instance-1", "runs", family,
                                   b["tuner"].replace(":", "_"), f"seed-{b['seed']}", "summary.json")
            with open(summary) as f:
                recorded = json.load(f)["best_cost"]
            check(float(own[0]["realistic"]) == recorded,
                  f"{family}: {own[0]['realistic']} re-simulated, {recorded!r} recorded")
        printed = sorted({r["family"] for r in rows if r["theta"].startswith("printed")})
        check(printed == ["smc", "sta"], f"printed sets for {printed}")
    p = subprocess.run([sys.executable, script, d, "--out", os.path.join(d, "x.csv")], capture_output=True, text=True,
                       env=env, cwd=root)
    check(p.returncode == 2 and "suite_peak_force.csv" in p.stderr, f"no tournament: exit {p.returncode}: {p.stderr}")
    check(not os.path.exists(os.path.join(d, "x.csv")), "a refused call wrote its file")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("transfer_table: ok")
