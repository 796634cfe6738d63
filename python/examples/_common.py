"""What the examples share: the command line (problem, budget, seed, output) and the run."""
import argparse

import auvtune


def parser(description: str, algorithm: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--problem", default="paper/smc", help="problem id (auvtune.problems())")
    p.add_argument("--instance", type=int, default=1)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="scenario override, as `auvtune --set` (repeatable)")
    p.add_argument("--budget", type=int, default=1000, help="objective evaluations")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=None, help="for batched evaluation (default: the cores)")
    p.add_argument("--algorithm", default=algorithm, help="the run's name in summary.json and compare's tables")
    p.add_argument("--out", required=True, help="run directory to write (summary.json, trace.csv)")
    p.add_argument("--force", action="store_true", help="replace a run already in --out")
    return p


def problem_of(args) -> auvtune.Problem:
    overrides = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"--set {item!r}: expected KEY=VALUE")
        overrides[key] = value
    return auvtune.Problem(args.problem, args.instance, overrides=overrides)


def run_of(args, problem: auvtune.Problem) -> auvtune.Run:
    return auvtune.Run(problem, args.budget, args.out, algorithm=args.algorithm, seed=args.seed,
                       threads=args.threads, force=args.force)


def report(run: auvtune.Run) -> None:
    print(f"{run.algorithm} on {run.problem}: {run.evaluations} evaluations, best {run.best_value!r}; "
          f"wrote {run.out_dir}/summary.json")
