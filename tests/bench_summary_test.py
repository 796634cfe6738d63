#!/usr/bin/env python3
"""scripts/bench_summary.py and scripts/core_check.py on synthetic inputs.

- bench_summary: the goal ratios come from the medians of the repetitions; an empty benchmark
  JSON (what Google Benchmark leaves when --benchmark_filter matches nothing) is no results,
  not a crash; cores.json gives the per-CPU line, flagged when the CPUs differ by more than
  5 %, and no line without it.
- core_check: each CPU of the affinity set is timed pinned to itself (a stand-in binary
  reports the CPU it was allowed to run on); a failing binary gives no entry; a missing
  one is exit 2.

Usage: bench_summary_test.py SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
summary = os.path.join(root, "scripts", "bench_summary.py")
core_check = os.path.join(root, "scripts", "core_check.py")
failures = 0


def check(name, condition, detail=""):
    global failures
    print(("ok   " if condition else "FAIL ") + name)
    if not condition:
        failures += 1
        print(detail)


def repetitions(name, times_ms):
    return [{"name": name, "run_name": name, "run_type": "iteration", "repetition_index": i,
             "family_index": 0, "per_family_instance_index": 0, "time_unit": "ms",
             "cpu_time": t, "real_time": t} for i, t in enumerate(times_ms)]


def write_results(d, cores):
    benchmarks = (repetitions("BM_RolloutStraightforward/smc", [5.0, 4.0, 6.0]) +
                  repetitions("BM_RolloutDouble/smc", [5.5, 5.0, 9.0]) +
                  repetitions("BM_RolloutDouble/fsmc", [6.0, 6.5, 6.25]))
    with open(os.path.join(d, "rollout_benchmark.json"), "w") as f:
        json.dump({"context": {"date": "2026-12-25", "host_name": "h", "num_cpus": 2, "mhz_per_cpu": 1},
                   "benchmarks": benchmarks}, f)
    open(os.path.join(d, "controller_step_benchmark.json"), "w").close()  # a filter matched none
    if cores is not None:
        with open(os.path.join(d, "cores.json"), "w") as f:
            json.dump(cores, f)


def run_summary(d):
    p = subprocess.run([sys.executable, summary, d], capture_output=True, text=True)
    text = open(os.path.join(d, "summary.md")).read() if p.returncode == 0 else ""
    return p, text


unequal = {"benchmark": "BM_RolloutStraightforward/smc", "before": {"0": 0.0049, "1": 0.0074},
           "after": {"0": 0.0050, "1": 0.0075}}
with tempfile.TemporaryDirectory() as d:
    write_results(d, unequal)
    p, text = run_summary(d)
    check("summary with an empty benchmark file: exit 0", p.returncode == 0, p.stderr)
    # Medians: straightforward 5.0, scalar SMC 5.5, FSMC 6.25 ms.
    check("scalar vs straightforward is the ratio of the medians (1.1)",
          "| project's scalar vs straightforward scalar 40 s SMC rollout time (double) | 1.1 | <= 1 | NO |" in text, text)
    check("FSMC vs SMC is the ratio of the medians (1.14)",
          "| FSMC vs SMC nominal 40 s rollout time (double) | 1.14 | <= 1.3 | yes |" in text, text)
    check("unequal CPUs: each CPU's times and the spread (7.5 / 4.9 ms = 53 % longer)",
          "cpu 0 4.9 / 5 ms, cpu 1 7.4 / 7.5 ms: **not equally fast: the slowest took 53 % longer" in text, text)
with tempfile.TemporaryDirectory() as d:
    write_results(d, {"benchmark": "B", "before": {"0": 0.0050, "1": 0.00512}, "after": {"0": 0.00505, "1": 0.0051}})
    p, text = run_summary(d)
    check("CPUs within 5 %: equally fast", "cpu 1 5.12 / 5.1 ms: equally fast within 5 %." in text, text)
with tempfile.TemporaryDirectory() as d:
    write_results(d, {"benchmark": "B", "before": {}, "after": {}})
    p, text = run_summary(d)
    check("no CPU timed: said so", "Per-CPU check: no CPU could be timed." in text, text)
with tempfile.TemporaryDirectory() as d:
    write_results(d, None)
    p, text = run_summary(d)
    check("no cores.json: no per-CPU line", p.returncode == 0 and "Per-CPU" not in text, text)

# core_check with stand-ins: one reports, as its CPU time in ms, the one CPU it may run on.
with tempfile.TemporaryDirectory() as d:
    fake = os.path.join(d, "fake_benchmark")
    with open(fake, "w") as f:
        f.write("#!/usr/bin/env python3\n"
                "import json, os\n"
                "cpus = sorted(os.sched_getaffinity(0))\n"
                "t = float(cpus[0] + 1) if len(cpus) == 1 else -1.0\n"
                "print(json.dumps({'benchmarks': [{'name': 'x', 'run_type': 'iteration', 'time_unit': 'ms',"
                " 'cpu_time': t, 'real_time': t}]}))\n")
    os.chmod(fake, 0o755)
    p = subprocess.run([sys.executable, core_check, fake], capture_output=True, text=True)
    got = json.loads(p.stdout) if p.returncode == 0 else None
    want = {str(c): (c + 1) * 1e-3 for c in os.sched_getaffinity(0)}
    check("core_check pins each CPU of the affinity set in turn", got is not None and
          set(got) == set(want) and all(abs(got[c] - want[c]) < 1e-12 for c in want), f"{p.stdout}{p.stderr}")
    failing = os.path.join(d, "failing_benchmark")
    with open(failing, "w") as f:
        f.write("#!/bin/sh\necho 'not json'\nexit 1\n")
    os.chmod(failing, 0o755)
    p = subprocess.run([sys.executable, core_check, failing], capture_output=True, text=True)
    check("core_check: a failing binary gives no entry", p.returncode == 0 and json.loads(p.stdout) == {},
          f"{p.returncode} {p.stdout}{p.stderr}")
    p = subprocess.run([sys.executable, core_check, os.path.join(d, "missing")], capture_output=True, text=True)
    check("core_check: a missing binary is exit 2, named",
          p.returncode == 2 and "'" + os.path.join(d, "missing") + "' is not an executable" in p.stderr, p.stderr)

print("all passed" if failures == 0 else f"{failures} failed")
sys.exit(0 if failures == 0 else 1)
