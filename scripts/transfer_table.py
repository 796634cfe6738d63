#!/usr/bin/env python3
"""Do tuned gains carry over? Each tournament's best run per family, priced on the others.

For every family, the best run of each committed suite tournament given (the row of its
tables/suite_peak_force.csv: lowest validated cost, which need not be the run with the
lowest cost found, the one behind f_ref) is evaluated with `auvtune simulate
--problem <suite>/<family> --instance 1 --json` on every suite given — its own and the
others — together with the paper's printed gains where the family has them. The value is
the problem's objective (for `robust`: the mean ITAE sum over its 4 scenarios). So one row
says, e.g., what the θ tuned on realistic instance 1 scores on the robust set, next to what
the θ tuned on the robust set scores there.

    scripts/transfer_table.py results/suite_realistic results/suite_robust [--out FILE.csv]

Paths are taken relative to the current directory; the paper's named sets and the default
binary are the repository's. Writes FILE.csv whole (a temporary file renamed at the end;
default runs/transfer-<UTC time>.csv, never a committed file unless named) and prints a
Markdown table. The binary is $AUVTUNE (default build/auvtune), data from $AUVTUNE_DATA_DIR as
usual. Exit 2 on bad input (a missing table, a run that is not on disk).
"""
import argparse
import csv
import datetime
import json
import os
import subprocess
import sys

PAPER_SETS = {"smc": ["paper-smc", "paper-smc-pso"], "sta": ["paper-sta-pso"]}


def fail(message):
    print("transfer_table.py: " + message, file=sys.stderr)
    sys.exit(2)


def tuner_dir(tuner):
    return tuner.replace(":", "_")


def best_runs(results):
    """{family: (suite, tuner, seed, summary path)} from RESULTS/tables/suite_peak_force.csv:
    the best run by validated cost of each problem at instance 1."""
    table = os.path.join(results, "tables", "suite_peak_force.csv")
    if not os.path.isfile(table):
        fail(f"{table}: no such file (a finished suite tournament has it)")
    out = {}
    with open(table, newline="") as f:
        reader = csv.DictReader(f)
        need = {"problem", "instance", "tuner", "seed"}
        if reader.fieldnames is None or not need <= set(reader.fieldnames):
            fail(f"{table}: needs the columns {', '.join(sorted(need))}")
        for row in reader:
            if row["instance"] != "1":
                continue
            if row["problem"].count("/") != 1:
                fail(f"{table}: problem '{row['problem']}' is not <suite>/<family>")
            suite, family = row["problem"].split("/")
            summary = os.path.join(results, "problems", f"{suite}_{family}", "instance-1", "runs",
                                   family, tuner_dir(row["tuner"]), f"seed-{row['seed']}", "summary.json")
            if not os.path.isfile(summary):
                fail(f"{summary}: the best run of {row['problem']} is not on disk")
            out[family] = (suite, row["tuner"], row["seed"], os.path.abspath(summary))
    if not out:
        fail(f"{table}: no problem at instance 1")
    return out


def objective(binary, problem, params):
    r = subprocess.run([binary, "simulate", "--problem", problem, "--instance", "1", "--params", params, "--json"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"simulate --problem {problem} --params {params}: {r.stderr.strip()}")
    try:
        j = json.loads(r.stdout)
    except json.JSONDecodeError as e:
        fail(f"simulate --problem {problem} --params {params}: not JSON ({e})")
    return j["problem_objective"]["value"] if "problem_objective" in j else j["objective"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+", help="finished suite tournaments (compare --suite … --out DIR)")
    ap.add_argument("--out", help="CSV to write (default runs/transfer-<UTC time>.csv)")
    a = ap.parse_args()
    # Paths as given, relative to where it was started; then from the repository root.
    a.results = [os.path.abspath(r) for r in a.results]
    out = os.path.abspath(a.out) if a.out else None
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    binary = os.environ.get("AUVTUNE") or os.path.join(root, "build", "auvtune")
    if os.sep in binary:
        binary = os.path.abspath(binary)
    os.chdir(root)
    if not os.access(binary, os.X_OK):
        fail(f"{binary}: not an executable (build first, or set AUVTUNE)")
    tournaments = [(r, best_runs(r)) for r in a.results]
    suites = [next(iter(runs.values()))[0] for _, runs in tournaments]
    if len(set(suites)) != len(suites):
        fail(f"the same suite twice: {', '.join(suites)}")
    families = [f for f in ("smc", "sta", "fsmc", "pid") if all(f in runs for _, runs in tournaments)]
    for f in ("smc", "sta", "fsmc", "pid"):
        if f not in families and any(f in runs for _, runs in tournaments):
            print(f"transfer_table.py: {f} left out (not in every tournament)", file=sys.stderr)
    if not families:
        fail("no family is in every tournament given")
    rows = []
    for family in families:
        sources = [(f"{runs[family][0]} best validated ({runs[family][1]} seed {runs[family][2]})", runs[family][3])
                   for _, runs in tournaments]
        sources += [(f"printed {name}", name) for name in PAPER_SETS.get(family, [])]
        for label, params in sources:
            row = {"family": family, "theta": label}
            for suite in suites:
                row[suite] = objective(binary, f"{suite}/{family}", params)
            rows.append(row)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    out = out or os.path.abspath(os.path.join("runs", f"transfer-{stamp}.csv"))
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    tmp = f"{out}.tmp.{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["family", "theta"] + suites, lineterminator="\n")
        w.writeheader()
        for row in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    os.replace(tmp, out)
    print("| family | θ | " + " | ".join(f"on {s} (instance 1)" for s in suites) + " |")
    print("|---|---|" + "---:|" * len(suites))
    for row in rows:
        print(f"| {row['family']} | {row['theta']} | " + " | ".join(f"{row[s]:.5g}" for s in suites) + " |")
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
