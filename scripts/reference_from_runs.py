#!/usr/bin/env python3
"""Reference values f_ref from the runs of a committed tournament.

For every (problem, instance) that the runs under RESULTS cover, the lowest best_cost of
any run, written in the format of suites/<suite>_reference.csv (problem, instance,
overrides, f_ref, tuner, budget, seed, date, status). The tuner column names the run's
directory, so a test can re-simulate it. Runs of a suite tournament (compare --suite /
--problem) carry their problem id and instance; runs of a plain `compare` on the paper
scenario carry neither, and --plain-as paper maps controller c to paper/c instance 1
(the nominal problem; the committed-results test checks the bits).

With --on SUITE, every run's best θ is evaluated on SUITE/<family> at the run's instance
instead (`auvtune simulate --problem`; the binary is $AUVTUNE, default build/auvtune): a
suite whose objective differs from the runs' one on the same scenarios — realistic_effort
against the realistic tournament — gets the best of the θ that tournament found.

With --merge FILE, a row of FILE is kept where it is below the runs' best (on a tie the
row naming the run wins; rows of FILE for pairs the runs do not cover are kept as they are).

    scripts/reference_from_runs.py results/suite_robust [--merge suites/robust_reference.csv] [--out FILE]
    scripts/reference_from_runs.py results/compare --plain-as paper --out suites/paper_reference.csv
    scripts/reference_from_runs.py results/suite_realistic --on realistic_effort --merge suites/realistic_effort_reference.csv

Writes to a new runs/reference-from-runs-<UTC time>.csv unless --out is given; never
edits FILE in place unless it is also --out.
"""
import argparse
import csv
import datetime
import json
import os
import subprocess
import sys
import tomllib

HEADER = ["problem", "instance", "overrides", "f_ref", "tuner", "budget", "seed", "date", "status"]


def fail(message):
    print("reference_from_runs.py: " + message, file=sys.stderr)
    sys.exit(2)


def base_of(suite):
    """The suite whose instances are `suite`'s scenarios (its `base`, else itself)."""
    path = os.path.join("suites", suite + ".toml")
    if not os.path.exists(path):
        fail(f"unknown suite '{suite}' (no {path})")
    with open(path, "rb") as f:
        t = tomllib.load(f)
    if "objective" in t and t["objective"].get("set_size", 0) > 0:
        return None  # a set problem: its instance k is a mean over other instances
    return t.get("base", suite)


def same_scenarios(run_suite, on_suite, where, skip):
    """--on is meaningful only where instance k of both suites is the same scenario."""
    a, b = base_of(run_suite), base_of(on_suite)
    if a is None or b is None or a != b:
        if skip:
            return False
        fail(f"{where}: a run of suite '{run_suite}', whose instances are not those of '{on_suite}'")
    return True


def evaluate(key, summary):
    """The objective of `summary`'s best theta on problem key = (id, instance)."""
    binary = os.environ.get("AUVTUNE", "build/auvtune")
    r = subprocess.run([binary, "simulate", "--problem", key[0], "--instance", str(key[1]), "--params", summary, "--json"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{binary} simulate --problem {key[0]} --params {summary}: {r.stderr.strip()}")
    j = json.loads(r.stdout)
    return float(j["problem_objective"]["value"] if "problem_objective" in j else j["objective"])  # the ITAE sum alone


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--plain-as", choices=["paper"], help="map plain compare runs (paper scenario) to paper/<c> instance 1")
    ap.add_argument("--on", help="evaluate every run's best theta on this suite's problem of the same family and instance")
    ap.add_argument("--skip-mismatched", action="store_true",
                    help="with --on: leave out runs on other scenarios instead of refusing them")
    ap.add_argument("--merge", help="an existing reference file whose lower rows are kept")
    ap.add_argument("--status", default="final", choices=["final", "provisional"])
    ap.add_argument("--out")
    a = ap.parse_args()
    if not os.path.isdir(a.results):
        fail(f"'{a.results}' is not a directory")

    best = {}     # (problem, instance) -> (cost, summary, directory)
    tuners, seeds = {}, {}
    for root, _, files in os.walk(a.results):
        if "summary.json" not in files:
            continue
        with open(os.path.join(root, "summary.json")) as f:
            s = json.load(f)
        if "problem" in s:
            key = (s["problem"], int(s["instance"]))
        elif a.plain_as == "paper":
            if s.get("scenario") != "paper" or s.get("horizon_s") != 40.0 or s.get("step_s") != 0.001:
                fail(f"{root}: not the nominal paper scenario (scenario {s.get('scenario')}, horizon {s.get('horizon_s')})")
            key = ("paper/" + s["controller"], 1)
        else:
            fail(f"{root}: a run without a problem id (a plain compare run): give --plain-as paper")
        cost = float(s["best_cost"])
        if a.on:
            if not same_scenarios(key[0].split("/")[0], a.on, root, a.skip_mismatched):
                continue
            key = (a.on + "/" + key[0].split("/")[1], key[1])
            cost = evaluate(key, os.path.join(root, "summary.json"))
        tuners.setdefault(key, set()).add(s["tuner"])
        seeds.setdefault(key, set()).add(int(s["seed"]))
        if key not in best or cost < best[key][0]:
            best[key] = (cost, s, os.path.relpath(root))
    if not best and not (a.skip_mismatched and a.merge):
        fail(f"no runs (summary.json) under '{a.results}'")

    today = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    rows = {}
    for key, (cost, s, where) in best.items():
        budgets = s["budget"]
        seeds_text = f"seed {min(seeds[key])}" if len(seeds[key]) == 1 else f"seeds {min(seeds[key])}-{max(seeds[key])}"
        what = f"{len(tuners[key])} tuner(s) with {seeds_text} at budget {budgets}"
        text = f"{s['tuner']} (best run of {where}: {what})"
        if a.on and s.get("problem") != key[0]:
            text = f"{s['tuner']} on {s['problem']} (its best theta evaluated here - the lowest of {where}: {what})"
        if "," in text or ";" in text:
            fail(f"{where}: a comma or semicolon in '{text}'")
        rows[key] = [key[0], str(key[1]), "", repr(cost), text, str(budgets), str(s["seed"]), today, a.status]
    if a.merge:
        with open(a.merge, newline="") as f:
            for r in csv.DictReader(f):
                if r["overrides"]:
                    fail(f"{a.merge}: row {r['problem']} {r['instance']} has overrides; merge handles the problems as defined")
                key = (r["problem"], int(r["instance"]))
                if key not in rows or float(r["f_ref"]) < float(rows[key][3]):
                    rows[key] = [r[h] for h in HEADER]

    out = a.out
    if not out:
        os.makedirs("runs", exist_ok=True)
        out = "runs/reference-from-runs-" + datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ") + ".csv"
    tmp = out + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(HEADER)
        for key in sorted(rows, key=lambda k: (k[0].split("/")[0], ["smc", "sta", "fsmc", "pid"].index(k[0].split("/")[1])
                                               if k[0].split("/")[1] in ("smc", "sta", "fsmc", "pid") else 9, k[1])):
            w.writerow(rows[key])
    os.replace(tmp, out)
    print("wrote " + out)


if __name__ == "__main__":
    main()
