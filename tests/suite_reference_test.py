#!/usr/bin/env python3
"""scripts/suite_reference.sh on a small case (paper suite, instance 2, budget 20, random
search and BOBYQA): each row's f_ref is the lower of its two kept runs, and each kept run's
best θ re-simulated on its (problem, instance) gives its best_cost bit for bit; the rows do
not depend on --jobs; a call given the same --keep-runs takes the runs it finds and makes
only the missing one, with the same rows; a kept run of other settings or whose θ no longer
gives its cost is refused (exit 2) and left alone; a failing tune gives a non-zero exit, no
CSV, and the other runs kept; bad input exits 2 and writes no file.

    suite_reference_test.py AUVTUNE_BINARY SOURCE_DIR"""
import csv
import json
import os
import subprocess
import sys
import tempfile

binary, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
script = os.path.join(root, "scripts", "suite_reference.sh")
env = dict(os.environ, AUVTUNE=binary)
tuners = ["random_search", "nlopt:LN_BOBYQA"]
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)


def run(*args, cwd):
    return subprocess.run(["bash", script, "paper", "--instance", "2", "--budget", "20", "--tuners", ",".join(tuners),
                           *args], capture_output=True, text=True, env=env, cwd=cwd)


def rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k != "date"} for r in csv.DictReader(f)]


with tempfile.TemporaryDirectory() as d:
    p = run("--keep-runs", "kept", "--jobs", "2", "--out", "a.csv", cwd=d)  # relative paths: from the caller
    check(p.returncode == 0, f"exit {p.returncode}: {p.stderr}")
    a = rows(os.path.join(d, "a.csv")) if p.returncode == 0 else []
    check(sorted(r["problem"] for r in a) == ["paper/fsmc", "paper/pid", "paper/smc", "paper/sta"], f"rows: {a}")
    for r in a:
        family = r["problem"].split("/")[1]
        costs = {}
        for t in tuners:
            summary = os.path.join(d, "kept", family, "instance-2", t.replace(":", "_"), "summary.json")
            with open(summary) as f:
                s = json.load(f)
            costs[t] = s["best_cost"]
            sim = subprocess.run([binary, "simulate", "--problem", r["problem"], "--instance", "2", "--params", summary,
                                  "--json"], capture_output=True, text=True)
            got = json.loads(sim.stdout)["objective"] if sim.returncode == 0 else None
            check(got == s["best_cost"], f"{summary}: best_cost {s['best_cost']!r}, its θ gives {got!r}")
            check(not os.path.exists(os.path.join(os.path.dirname(summary), "trace.csv")), f"{summary}: trace kept")
        best = min(tuners, key=lambda t: costs[t])
        check(float(r["f_ref"]) == costs[best] and r["tuner"].startswith(best + " ("),
              f"{r['problem']}: row {r['f_ref']} {r['tuner']}, kept runs {costs}")
        check(r["instance"] == "2" and r["budget"] == "20" and r["seed"] == "1" and r["status"] == "final", f"row {r}")

    p = run("--jobs", "1", "--out", os.path.join(d, "b.csv"), cwd=root)
    check(p.returncode == 0 and rows(os.path.join(d, "b.csv")) == a, f"--jobs 1 gives other rows: {p.stderr}")

    gone = os.path.join(d, "kept", "pid", "instance-2", "random_search", "summary.json")
    if os.path.exists(gone):
        os.remove(gone)
    p = run("--keep-runs", "kept", "--out", "c.csv", cwd=d)
    check(p.returncode == 0 and rows(os.path.join(d, "c.csv")) == a, f"resumed call gives other rows: {p.stderr}")
    check(p.stderr.count(" kept in ") == 7 and p.stderr.count(" done (") == 1,
          f"resumed call should take 7 runs and make 1:\n{p.stderr}")

    # A kept run made with other settings, or whose θ no longer gives its cost, is refused
    # before any work (exit 2, naming it) and left as it is.
    before = open(os.path.join(d, "kept", "smc", "instance-2", "random_search", "summary.json")).read()
    p = run("--budget", "21", "--keep-runs", "kept", "--out", "e.csv", cwd=d)  # the later --budget wins
    check(p.returncode == 2 and "other settings" in p.stderr and "budget" in p.stderr, f"budget 21: {p.returncode} {p.stderr}")
    check(open(os.path.join(d, "kept", "smc", "instance-2", "random_search", "summary.json")).read() == before,
          "a refused kept run was changed")
    tampered = os.path.join(d, "kept", "sta", "instance-2", "nlopt_LN_BOBYQA", "summary.json")
    with open(tampered) as f:
        s = json.load(f)
    s["best_cost"] *= 0.5
    with open(tampered, "w") as f:
        json.dump(s, f)
    p = run("--keep-runs", "kept", "--out", "e.csv", cwd=d)
    check(p.returncode == 2 and "its θ gives" in p.stderr and "sta/instance-2" in p.stderr, f"tampered: {p.returncode} {p.stderr}")
    check(not os.path.exists(os.path.join(d, "e.csv")), "a refused call wrote its CSV")

    # A tune that fails (a wrapper around the binary fails for PID): non-zero exit, no CSV, the
    # other runs finished and kept.
    wrapper = os.path.join(d, "failing_auvtune")
    with open(wrapper, "w") as f:
        f.write(f'#!/bin/sh\ncase "$*" in *"tune --problem paper/pid"*) echo "made to fail" >&2; exit 3 ;; esac\n'
                f'exec {binary} "$@"\n')
    os.chmod(wrapper, 0o755)
    p = subprocess.run(["bash", script, "paper", "--instance", "3", "--budget", "20", "--tuners", "random_search",
                        "--keep-runs", "kept3", "--jobs", "2", "--out", "f.csv"], capture_output=True, text=True,
                       env=dict(env, AUVTUNE=wrapper), cwd=d)
    check(p.returncode != 0 and not os.path.exists(os.path.join(d, "f.csv")), f"failing tune: {p.returncode} {p.stderr}")
    made = sorted(x for x in os.listdir(os.path.join(d, "kept3")) if os.path.exists(
        os.path.join(d, "kept3", x, "instance-3", "random_search", "summary.json")))
    check(made == ["fsmc", "smc", "sta"], f"failing tune: kept {made}")

    small = ["--budget", "20", "--tuners", "random_search"]
    for bad, says in ((["--tuners", "random_search,no_such_tuner"], "no_such_tuner"), (small + ["--instance", "16"], "instances 1-15"),
                      (small + ["--jobs", "0"], "--jobs"), (["--tuners", "random_search", "--budget", "-3"], "--budget"),
                      (small + ["--tuners", "random_search,random_search"], "twice"),
                      (small + ["--out", "no/such/dir/x.csv"], "does not exist")):
        p = subprocess.run(["bash", script, "paper", "--out", "bad.csv", *bad], capture_output=True, text=True, env=env,
                           cwd=d)
        check(p.returncode == 2 and says in p.stderr, f"{bad}: exit {p.returncode}: {p.stderr}")
        check(not os.path.exists(os.path.join(d, "bad.csv")), f"{bad}: wrote a file")

for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
