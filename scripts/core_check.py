#!/usr/bin/env python3
"""Times one short benchmark pinned to each CPU this process may run on.

Usage: core_check.py BENCHMARK_BINARY

Runs the straightforward scalar SMC rollout of BENCHMARK_BINARY (build/rollout_benchmark's
BM_RolloutStraightforward/smc) once per CPU of this process's affinity set, pinned
to that CPU, and prints one JSON object {"<cpu>": CPU seconds per iteration, ...} on stdout.
A VM's cores are not always equally fast (README, "Benchmarks"), and a slow one bounds every
2-thread figure: scripts/bench.sh runs this before and after its benchmarks and
scripts/bench_summary.py reports the two. A CPU that cannot be pinned or whose run fails is
left out; exit 0 unless the binary is missing (2).
"""
import json
import os
import subprocess
import sys

from bench_summary import TIME_UNIT_S

PATTERN = "^BM_RolloutStraightforward/smc$"


def main(argv):
    if len(argv) < 2 or not os.access(argv[1], os.X_OK):
        print(__doc__, file=sys.stderr)
        if len(argv) >= 2:
            print(f"core_check: '{argv[1]}' is not an executable", file=sys.stderr)
        return 2
    binary = argv[1]
    times = {}
    for cpu in sorted(os.sched_getaffinity(0)):
        try:
            p = subprocess.run([binary, f"--benchmark_filter={PATTERN}", "--benchmark_min_time=0.2",
                                "--benchmark_format=json"], capture_output=True, text=True,
                               preexec_fn=lambda c=cpu: os.sched_setaffinity(0, {c}))
            runs = [b for b in json.loads(p.stdout)["benchmarks"]
                    if b.get("run_type", "iteration") == "iteration" and not b.get("error_occurred")]
        except (OSError, ValueError, KeyError, subprocess.SubprocessError):
            continue
        if p.returncode == 0 and runs:
            times[str(cpu)] = runs[0]["cpu_time"] * TIME_UNIT_S[runs[0].get("time_unit", "ns")]
    print(json.dumps(times))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
