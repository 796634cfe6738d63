#!/usr/bin/env python3
"""Evaluations per second: auvtune.Problem.evaluate_batch on N uniform random points versus
`auvtune tune --tuner random_search --budget N` (the same problem and thread count; the
tuner's rate is its summary's evaluations_used / wall_time_s, the run without validation).
Each side is measured `--repeats` times and the best rate kept (the machine is shared).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch_benchmark.py --binary build/auvtune
"""
import argparse
import json
import subprocess
import time

import numpy as np

import auvtune


def main() -> None:
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--binary", default="build/auvtune")
    a.add_argument("--problem", default="paper/smc")
    a.add_argument("--points", type=int, default=1000)
    a.add_argument("--threads", type=int, default=2)
    a.add_argument("--repeats", type=int, default=3)
    a.add_argument("--seed", type=int, default=1)
    args = a.parse_args()

    p = auvtune.Problem(args.problem)
    X = np.random.default_rng(args.seed).uniform(p.lower_bounds, p.upper_bounds, size=(args.points, p.dimension))
    py_rates, cli_rates = [], []
    for _ in range(args.repeats):
        start = time.perf_counter()
        p.evaluate_batch(X, threads=args.threads)
        py_rates.append(args.points / (time.perf_counter() - start))
        out = subprocess.run([args.binary, "tune", "--problem", args.problem, "--tuner", "random_search",
                              "--budget", str(args.points), "--threads", str(args.threads), "--seed", str(args.seed),
                              "--json", "--quiet"], check=True, capture_output=True, text=True).stdout
        s = json.loads(out)
        cli_rates.append(s["evaluations_used"] / s["wall_time_s"])
    py, cli = max(py_rates), max(cli_rates)
    print(f"problem {args.problem}, {args.points} points, {args.threads} threads, best of {args.repeats}")
    print(f"python evaluate_batch      : {py:10.1f} evaluations/s  (all: {', '.join(f'{r:.1f}' for r in py_rates)})")
    print(f"tune --tuner random_search : {cli:10.1f} evaluations/s  (all: {', '.join(f'{r:.1f}' for r in cli_rates)})")
    print(f"ratio python / tune        : {py / cli:10.3f}")


if __name__ == "__main__":
    main()
