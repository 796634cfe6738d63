#!/usr/bin/env python3
"""scripts/bench_ab_compare.py on synthetic samples: the same distribution on both sides is
"no significant change" (exit 0), a 20 % slower candidate is flagged (exit 1), a faster one
is not a slowdown, and the report carries no terminal colour codes."""
import json
import os
import random
import subprocess
import sys
import tempfile

script = os.path.join(sys.argv[1], "scripts", "bench_ab_compare.py")


def write(directory, side, rep, times):
    benchmarks = [{"name": n, "run_type": "iteration", "cpu_time": t, "real_time": t, "time_unit": "ms"}
                  for n, t in times.items()]
    benchmarks.append({"name": "BM_X_mean", "run_type": "aggregate", "cpu_time": 1e9, "time_unit": "ms"})
    with open(os.path.join(directory, f"{side}-{rep}.json"), "w") as f:
        json.dump({"benchmarks": benchmarks}, f)


def run(scale_b):
    rng = random.Random(4)
    with tempfile.TemporaryDirectory() as d:
        for rep in range(1, 12):
            write(d, "a", rep, {"BM_X": 10.0 * (1 + 0.02 * rng.random()), "BM_Y/real_time": 5 + rng.random() * 0.1})
            write(d, "b", rep, {"BM_X": 10.0 * scale_b * (1 + 0.02 * rng.random()),
                                "BM_Y/real_time": 5 + rng.random() * 0.1})
        p = subprocess.run([sys.executable, script, d], capture_output=True, text=True)
        return p.returncode, p.stdout


failures = []
code, out = run(1.0)
if code != 0 or "SLOWER" in out:
    failures.append(f"same distribution flagged: exit {code}\n{out}")
code, out = run(1.2)
if code != 1 or "BM_X" not in out or "SLOWER" not in out:
    failures.append(f"20 % slowdown not flagged: exit {code}\n{out}")
if "\x1b[" in out:
    failures.append("colour codes in the report")
code, out = run(0.8)
if code != 0 or "faster" not in out:
    failures.append(f"a speed-up reported as a slowdown: exit {code}\n{out}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("bench_ab_compare: 3 cases as expected")
