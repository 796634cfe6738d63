#!/usr/bin/env python3
"""scripts/reference_from_runs.py against the committed results: the paper suite's rows that
name results/compare are exactly what the script derives from it (every column but the date); a run
whose best_cost its θ does not give on its problem is refused with exit 2 naming it; --merge
never raises a row, and merging reference files alone keeps every row of both.

    reference_from_runs_test.py AUVTUNE_BINARY SOURCE_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

binary, root = sys.argv[1], sys.argv[2]
script = os.path.join(root, "scripts", "reference_from_runs.py")
env = dict(os.environ, AUVTUNE=binary)
failures = []


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True, env=env)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check(condition, message):
    if not condition:
        failures.append(message)


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "paper.csv")
    p = run(os.path.join(root, "results", "compare"), "--plain-as", "paper", "--out", out)
    check(p.returncode == 0, f"paper: exit {p.returncode}: {p.stderr}")
    if p.returncode == 0:
        made = rows(out)
        committed = [r for r in rows(os.path.join(root, "suites", "paper_reference.csv")) if "results/compare/" in r["tuner"] and r["instance"] == "1"]
        strip = lambda rs: [{k: v for k, v in r.items() if k != "date"} for r in rs]
        check(strip(made) == strip(committed), f"paper rows differ from the committed ones:\n{made}\n{committed}")

    # A run whose best_cost is not what its θ gives on its problem (made with --set, say).
    source = os.path.join(root, "results", "reference_runs")
    bad = os.path.join(d, "bad", "run")
    shutil.copytree(os.path.join(source, "realistic_effort_sta_crs2_seed1"), bad)
    with open(os.path.join(bad, "summary.json")) as f:
        s = json.load(f)
    s["best_cost"] = s["best_cost"] * 0.5
    with open(os.path.join(bad, "summary.json"), "w") as f:
        json.dump(s, f)
    p = run(os.path.join(d, "bad"), "--out", os.path.join(d, "bad.csv"))
    check(p.returncode == 2 and "gives" in p.stderr and "bad/run" in p.stderr, f"bad run: exit {p.returncode}: {p.stderr}")
    check(not os.path.exists(os.path.join(d, "bad.csv")), "a refused run left a file behind")

    # --merge: a lower row of the file stays; the file's other rows stay; files alone merge.
    low = os.path.join(d, "low.csv")
    with open(low, "w") as f:
        f.write("problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n"
                "paper/smc,1,,1.5,made up,1,1,2000-01-01,provisional\n"
                "paper/smc,7,,3.0,made up,1,1,2000-01-01,provisional\n")
    p = run(os.path.join(root, "results", "compare"), "--plain-as", "paper", "--merge", low, "--out", out)
    check(p.returncode == 0, f"merge: exit {p.returncode}: {p.stderr}")
    if p.returncode == 0:
        got = {(r["problem"], r["instance"]): r["f_ref"] for r in rows(out)}
        check(got.get(("paper/smc", "1")) == "1.5", f"merge raised a lower row: {got}")
        check(got.get(("paper/smc", "7")) == "3.0", f"merge dropped a row: {got}")
        check(len(got) == 5, f"merge: {len(got)} rows")
    empty = os.path.join(d, "empty")
    os.mkdir(empty)
    paper = rows(os.path.join(root, "suites", "paper_reference.csv"))
    p = run(empty, "--merge", low, "--merge", os.path.join(root, "suites", "paper_reference.csv"), "--out", out)
    check(p.returncode == 0, f"files alone: exit {p.returncode}: {p.stderr}")
    if p.returncode == 0:
        got = {(r["problem"], r["instance"]): r["f_ref"] for r in rows(out)}
        check(len(got) == len({(r["problem"], r["instance"]) for r in paper} | {("paper/smc", "7")}), f"files alone: {len(got)} rows")
        check(got[("paper/smc", "1")] == "1.5", "files alone: the lower row of the first file was raised")
    p = run(empty, "--out", out)
    check(p.returncode == 2 and "no usable runs" in p.stderr, f"nothing to do: exit {p.returncode}: {p.stderr}")

    # A tie keeps the better-documented row, in either order: final over provisional, then a
    # row naming a run over one that does not.
    prov = os.path.join(d, "prov.csv")
    fin = os.path.join(d, "fin.csv")
    with open(prov, "w") as f:
        f.write("problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n"
                "paper/smc,9,,2.5,pso (best run of results/x: 1 tuner(s)),5000,1,2000-01-01,provisional\n"
                "paper/smc,10,,2.5,pso (pso alone),5000,1,2000-01-01,final\n")
    with open(fin, "w") as f:
        f.write("problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n"
                "paper/smc,9,,2.5,pso (best of pso and crs2),5000,1,2000-01-01,final\n"
                "paper/smc,10,,2.5,pso (best run of results/y: 2 tuner(s)),5000,1,2000-01-01,final\n")
    for files in ((prov, fin), (fin, prov)):
        p = run(empty, "--merge", files[0], "--merge", files[1], "--out", out)
        got = {r["instance"]: (r["status"], r["tuner"]) for r in rows(out)} if p.returncode == 0 else {}
        check(got.get("9") == ("final", "pso (best of pso and crs2)") and
              got.get("10") == ("final", "pso (best run of results/y: 2 tuner(s))"), f"tie, order {files}: {got} {p.stderr}")

    # --all-instances: the best θ of a pair priced on every other instance of its problem;
    # each row's value is what `simulate` gives that θ there, and says where θ came from.
    src = os.path.join(root, "results", "reference_runs", "paper", "pid", "instance-14", "nlopt_GN_CRS2_LM")
    check(os.path.isdir(src), f"{src}: the kept run this case uses is missing")
    if os.path.isdir(src):
        shutil.copytree(src, os.path.join(d, "across", "run"))
        p = run(os.path.join(d, "across"), "--all-instances", "--out", out)
        got = {int(r["instance"]): r for r in rows(out)} if p.returncode == 0 else {}
        check(sorted(got) == list(range(1, 16)), f"--all-instances: exit {p.returncode} {p.stderr} {sorted(got)}")
        for k in (2, 9):
            sim = subprocess.run([binary, "simulate", "--problem", "paper/pid", "--instance", str(k), "--params",
                                  os.path.join(src, "summary.json"), "--json"], capture_output=True, text=True)
            want = json.loads(sim.stdout)["objective"] if sim.returncode == 0 else None
            row = got.get(k, {})
            check(row.get("f_ref") == repr(want) and "on paper/pid instance 14" in row.get("tuner", ""),
                  f"--all-instances, instance {k}: {row} against simulate's {want!r}")
        with open(os.path.join(src, "summary.json")) as f:
            check(got.get(14, {}).get("f_ref") == repr(json.load(f)["best_cost"]), f"--all-instances, own instance: {got.get(14)}")

    # --need-tuners K: a pair whose runs come from fewer than K tuners is provisional.
    one = os.path.join(d, "one", "run")
    shutil.copytree(os.path.join(source, "realistic_effort_sta_crs2_seed1"), one)
    for k, status in ((1, "final"), (2, "provisional")):
        p = run(os.path.join(d, "one"), "--need-tuners", str(k), "--out", out)
        check(p.returncode == 0 and [r["status"] for r in rows(out)] == [status],
              f"--need-tuners {k}: exit {p.returncode}: {p.stderr} {rows(out) if p.returncode == 0 else ''}")

# Runs of another suite: refused with --on alone, taken with --any-suite, each θ priced on the
# target problem; the committed realistic/fsmc row is the robust tournament's best FSMC θ there.
with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "r.csv")
    robust = os.path.join(root, "results", "suite_robust", "problems", "robust_fsmc")
    p = run(robust, "--on", "realistic", "--out", out)
    check(p.returncode == 2 and "not those of 'realistic'" in p.stderr, f"other suite: exit {p.returncode}: {p.stderr}")
    p = run(robust, "--any-suite", "--out", out)
    check(p.returncode == 2 and "needs --on" in p.stderr, f"--any-suite alone: exit {p.returncode}: {p.stderr}")
    p = run(robust, "--on", "realistic", "--any-suite", "--out", out)
    check(p.returncode == 0, f"--any-suite: exit {p.returncode}: {p.stderr}")
    if p.returncode == 0:
        got = {(r["problem"], r["instance"]): r for r in rows(out)}
        committed = {(r["problem"], r["instance"]): r for r in rows(os.path.join(root, "suites", "realistic_reference.csv"))}
        row = got.get(("realistic/fsmc", "1"))
        check(row is not None and row["f_ref"] == committed[("realistic/fsmc", "1")]["f_ref"],
              f"--any-suite: {row} against the committed {committed[('realistic/fsmc', '1')]}")
        check(row is not None and "on robust/fsmc" in row["tuner"], f"--any-suite: the row does not say where θ came from: {row}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("reference_from_runs: ok")
