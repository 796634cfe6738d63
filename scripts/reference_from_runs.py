#!/usr/bin/env python3
"""Reference values f_ref from the runs of a finished tournament (or single kept runs).

For every (problem, instance) that the runs under RESULTS cover, the lowest best_cost of
any run, written in the format of suites/<suite>_reference.csv (problem, instance,
overrides, f_ref, tuner, budget, seed, date, status). The tuner column names the run's
directory, so a test can re-simulate it. Runs of a suite tournament (compare --suite /
--problem) and of `tune --problem` carry their problem id and instance; runs of a plain
`compare` on the paper scenario carry neither, and --plain-as paper maps controller c to
paper/c instance 1 (the nominal problem). A row's run is re-simulated on the row's
problem before it is written (`auvtune simulate --problem`; the binary is $AUVTUNE,
default build/auvtune): a run made with --set or --horizon, whose best_cost belongs to
another problem, is refused (exit 2), as is a tournament whose compare.json has overrides.

With --on SUITE, every run's best θ is evaluated on SUITE/<family> at the run's instance
instead: a suite whose objective differs from the runs' on the same scenarios —
realistic_effort against the realistic tournament — gets the best of the θ found there.
Runs on other scenarios are refused, or left out with --skip-mismatched; with --any-suite
they are taken too, each θ evaluated on SUITE/<family> at the run's instance number — any
θ's value is an upper bound of a problem's best, wherever it was tuned (the robust
tournament's θ priced on realistic instance 1).

With --all-instances, each (problem, instance)'s best θ so found is also evaluated on every
other instance of that problem: a θ tuned on one instance bounds the best of every other one,
and a tuner that missed a good basin on instance k is then corrected by one that found it on
instance j (paper PID: one θ found on instance 3 scores 0.33 on instance 2, whose own PSO and
CRS2 runs stopped at 1.59). Such a row says which instance its θ came from.

With --need-tuners K, a (problem, instance) whose own runs (made on it, not priced from
another instance) come from fewer than K tuners is written with status provisional (PSO's run
kept, CRS2's not made yet).

With --merge FILE (repeatable: files in turn), a row of FILE is kept where it is not above
the best so far (on a tie, the row of FILE replaces it unless it is less documented: a final
row beats a provisional one, then one that names a run beats one that does not); rows of FILE for pairs
nothing else covers, and rows with overrides, are kept as they are. RESULTS may be an empty
directory, to merge reference files alone.

    scripts/reference_from_runs.py results/suite_robust [--merge suites/robust_reference.csv] [--out FILE]
    scripts/reference_from_runs.py results/compare --plain-as paper --out suites/paper_reference.csv
    scripts/reference_from_runs.py results/suite_realistic --on realistic_effort --merge suites/realistic_effort_reference.csv

Paths are taken relative to the current directory; the script then works from the
repository root (suites/, build/auvtune), and the run directories it names are relative to
that root. Writes a new runs/reference-from-runs-<UTC time>-<pid>.csv unless --out is
given (written whole, then renamed); never edits FILE in place unless it is also --out.
"""
import argparse
import csv
import datetime
import functools
import json
import math
import os
import subprocess
import sys

HEADER = ["problem", "instance", "overrides", "f_ref", "tuner", "budget", "seed", "date", "status"]
FAMILY_ORDER = ["smc", "sta", "fsmc", "pid"]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class BadInput(Exception):
    pass


def fail(message):
    raise BadInput(message)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")


def field(s, name, where):
    if name not in s:
        fail(f"{where}: summary.json has no '{name}'")
    return s[name]


def family_of(problem, where):
    if problem.count("/") != 1 or not all(problem.split("/")):
        fail(f"{where}: problem id '{problem}' is not <suite>/<family>")
    return problem.split("/")


@functools.lru_cache(maxsize=None)
def suite_file(suite):
    """suites/<suite>.toml, parsed."""
    import tomllib  # Python >= 3.11 (Debian 12); only --on and --all-instances need it
    path = os.path.join("suites", suite + ".toml")
    if not os.path.exists(path):
        fail(f"unknown suite '{suite}' (no {path})")
    with open(path, "rb") as f:
        return tomllib.load(f)


def instances_of(suite):
    """The number of instances of `suite`."""
    return int(suite_file(suite).get("instances", 1))


def base_of(suite):
    """The suite whose instances are `suite`'s scenarios (its `base`, else itself); None for a set."""
    t = suite_file(suite)
    if "objective" in t and t["objective"].get("set_size", 0) > 0:
        return None  # a set problem: its instance k is a mean over other instances
    return t.get("base", suite)


def evaluate(key, summary):
    """The objective of `summary`'s best θ on problem key = (id, instance): the problem's own
    objective (the effort-priced value on realistic_effort, the ITAE sum on realistic)."""
    binary = os.environ.get("AUVTUNE", "build/auvtune")
    try:
        r = subprocess.run([binary, "simulate", "--problem", key[0], "--instance", str(key[1]), "--params", summary,
                            "--json"], capture_output=True, text=True)
    except OSError as e:
        fail(f"cannot run {binary} (set AUVTUNE to the auvtune binary): {e}")
    if r.returncode != 0:
        fail(f"{binary} simulate --problem {key[0]} --instance {key[1]} --params {summary}: {r.stderr.strip()}")
    j = json.loads(r.stdout)
    return float(j["problem_objective"]["value"] if "problem_objective" in j else j["objective"])


def tournament_overrides(root, top):
    """The overrides of the tournament a run directory belongs to (compare.json above it)."""
    d = root
    while True:
        c = os.path.join(d, "compare.json")
        if os.path.exists(c):
            j = read_json(c)
            return j.get("overrides", []), j.get("scenario_file", "")
        if os.path.abspath(d) == os.path.abspath(top) or os.path.dirname(d) == d:
            return [], ""
        d = os.path.dirname(d)


def collect(a):
    best = {}  # (problem, instance) -> (cost, summary, directory, evaluated)
    tuners, seeds = {}, {}  # of the runs whose θ was priced on a key
    own = {}  # key -> tuners of the runs made on that key itself (for --need-tuners)
    for root, dirs, files in os.walk(a.results):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))  # no staged/replaced leftovers; fixed order
        if "summary.json" not in files:
            continue
        where = os.path.relpath(root)
        s = read_json(os.path.join(root, "summary.json"))
        overrides, scenario_file = tournament_overrides(root, a.results)
        if overrides or scenario_file:
            fail(f"{where}: its tournament was made with overrides {overrides} {scenario_file}: not the problem as defined")
        if "problem" in s:
            key = (s["problem"], int(field(s, "instance", where)))
            family_of(key[0], where)
        elif a.plain_as == "paper":
            if s.get("scenario") != "paper":
                fail(f"{where}: scenario '{s.get('scenario')}', not the nominal paper scenario")
            key = ("paper/" + field(s, "controller", where), 1)
        else:
            fail(f"{where}: a run without a problem id (a plain compare run): give --plain-as paper")
        cost = field(s, "best_cost", where)
        if not isinstance(cost, (int, float)) or not math.isfinite(cost) or cost <= 0:
            fail(f"{where}: best_cost {cost!r} is not a positive finite number")
        evaluated = False
        if a.on:
            run_suite = key[0].split("/")[0]
            if (base_of(run_suite) is None or base_of(run_suite) != base_of(a.on)) and not a.any_suite:
                if a.skip_mismatched:
                    continue
                fail(f"{where}: a run of suite '{run_suite}', whose instances are not those of '{a.on}'")
            key = (a.on + "/" + key[0].split("/")[1], key[1])
            cost = evaluate(key, os.path.join(root, "summary.json"))
            evaluated = True
        own.setdefault(key, set()).add(field(s, "tuner", where))
        tuners.setdefault(key, set()).add(field(s, "tuner", where))
        seeds.setdefault(key, set()).add(int(field(s, "seed", where)))
        if key not in best or cost < best[key][0]:
            best[key] = (float(cost), s, where, evaluated)
    if a.all_instances:  # each pair's best θ on every other instance of its problem
        for key, (cost, s, where, evaluated) in sorted(best.items()):
            for k in range(1, instances_of(key[0].split("/")[0]) + 1):
                if k == key[1] or (s.get("instance", 1) == k and s.get("problem") == key[0]):
                    continue
                target = (key[0], k)
                value = evaluate(target, os.path.join(where, "summary.json"))
                tuners.setdefault(target, set()).add(s["tuner"])
                seeds.setdefault(target, set()).add(int(s["seed"]))
                if target not in best or value < best[target][0]:
                    best[target] = (float(value), s, where, True)
    return best, tuners, seeds, own


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--plain-as", choices=["paper"], help="map plain compare runs (paper scenario) to paper/<c> instance 1")
    ap.add_argument("--on", help="evaluate every run's best theta on this suite's problem of the same family and instance")
    ap.add_argument("--skip-mismatched", action="store_true",
                    help="with --on: leave out runs on other scenarios instead of refusing them")
    ap.add_argument("--any-suite", action="store_true",
                    help="with --on: take runs of any suite too (a theta's value is an upper bound of the best "
                         "wherever it was tuned), each evaluated at the run's instance number")
    ap.add_argument("--merge", action="append", default=[],
                    help="an existing reference file whose rows are kept where not above (repeatable)")
    ap.add_argument("--status", default="final", choices=["final", "provisional"])
    ap.add_argument("--need-tuners", type=int, default=0, metavar="K",
                    help="a (problem, instance) whose own runs come from fewer than K tuners gets status provisional")
    ap.add_argument("--all-instances", action="store_true",
                    help="evaluate each (problem, instance)'s best theta on every other instance of the problem "
                         "too: a theta tuned on one instance bounds the best of the others")
    ap.add_argument("--out")
    a = ap.parse_args()
    if a.skip_mismatched and not a.on:
        fail("--skip-mismatched needs --on")
    if a.any_suite and not a.on:
        fail("--any-suite needs --on")
    if a.plain_as and a.on:
        fail("--plain-as and --on exclude each other")
    a.results = os.path.abspath(a.results)
    a.merge = [os.path.abspath(m) for m in a.merge]
    a.out = os.path.abspath(a.out) if a.out else None
    for name in ("AUVTUNE", "AUVTUNE_DATA_DIR"):  # paths given relative to where it was started
        if os.environ.get(name) and os.sep in os.environ[name]:
            os.environ[name] = os.path.abspath(os.environ[name])
    os.chdir(ROOT)
    if not os.path.isdir(a.results):
        fail(f"'{a.results}' is not a directory")
    for m in a.merge:
        if not os.path.isfile(m):
            fail(f"--merge '{m}': no such file")
    if a.out and not os.path.isdir(os.path.dirname(a.out)):
        fail(f"--out '{a.out}': its directory does not exist")

    best, tuners, seeds, own = collect(a)
    if not best and not a.merge:
        fail(f"no usable runs (summary.json) under '{a.results}'" + (" (all on other scenarios)" if a.on else ""))

    today = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    rows = {}
    for key, (cost, s, where, evaluated) in best.items():
        if not evaluated:  # a run made on another definition of the problem is refused here
            again = evaluate(key, os.path.join(where, "summary.json"))
            if again != cost:
                fail(f"{where}: best_cost {cost!r} but its θ gives {again!r} on {key[0]} instance {key[1]} "
                     "(a run made with --set/--horizon?)")
        seeds_text = f"seed {min(seeds[key])}" if len(seeds[key]) == 1 else f"seeds {min(seeds[key])}-{max(seeds[key])}"
        what = f"{len(tuners[key])} tuner(s) with {seeds_text} at budget {s['budget']}"
        text = f"{s['tuner']} (best run of {where}: {what})"
        if evaluated and s.get("instance", 1) != key[1]:
            text = (f"{s['tuner']} on {s.get('problem', key[0])} instance {s.get('instance', 1)} (its best theta evaluated "
                    f"here - the lowest of {where}: {what})")
        elif evaluated and s.get("problem") != key[0]:
            text = f"{s['tuner']} on {s['problem']} (its best theta evaluated here - the lowest of {where}: {what})"
        if "," in text or ";" in text:
            fail(f"{where}: a comma or semicolon in '{text}'")
        status = "provisional" if len(own.get(key, ())) < a.need_tuners else a.status
        rows[key] = [key[0], str(key[1]), "", repr(cost), text, str(s["budget"]), str(s["seed"]), today, status]
    def rank(status, how):  # on a tie the better-documented row wins: final over provisional, then naming a run
        return (status == "final", "results/" in how)

    kept = []  # rows with overrides: passed through
    for merge in a.merge:
        with open(merge, newline="") as f:
            lines = [line for line in f if not line.startswith("#")]
        for n, r in enumerate(csv.DictReader(lines), start=2):
            if set(HEADER) - set(r) or any(r[h] is None for h in HEADER):
                fail(f"{merge}: row {n} lacks a column of {','.join(HEADER)}")
            if any(";" in r[h] for h in HEADER if h != "overrides") or any("," in r[h] for h in HEADER):
                fail(f"{merge}: row {n} has a comma or semicolon inside a cell")
            if r["overrides"]:
                if [r[h] for h in HEADER] not in kept:
                    kept.append([r[h] for h in HEADER])
                continue
            try:
                key, value = (r["problem"], int(r["instance"])), float(r["f_ref"])
            except ValueError as e:
                fail(f"{merge}: row {n}: {e}")
            if key not in rows or value < float(rows[key][3]) or (value == float(rows[key][3]) and
                                                                   rank(r["status"], r["tuner"]) >= rank(rows[key][8], rows[key][4])):
                rows[key] = [r[h] for h in HEADER]

    def order(k):
        suite, fam = k[0].split("/")
        return (suite, FAMILY_ORDER.index(fam) if fam in FAMILY_ORDER else len(FAMILY_ORDER), fam, k[1])

    out = a.out
    if not out:
        os.makedirs("runs", exist_ok=True)
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        out = os.path.join(ROOT, "runs", f"reference-from-runs-{stamp}-{os.getpid()}.csv")
    tmp = out + f".tmp.{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(HEADER)
        for key in sorted(rows, key=order):
            w.writerow(rows[key])
        for row in kept:
            w.writerow(row)
    os.replace(tmp, out)
    print("wrote " + os.path.relpath(out))


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print("reference_from_runs.py: " + str(e), file=sys.stderr)
        sys.exit(2)
