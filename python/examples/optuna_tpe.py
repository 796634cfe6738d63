#!/usr/bin/env python3
"""Optuna's TPE sampler (seeded) on an auvtune problem, one trial per evaluation.

    PYTHONPATH=build/python python3 python/examples/optuna_tpe.py --budget 1000 --seed 1 --out runs/py-tpe-1
"""
import numpy as np
import optuna

import _common


def main() -> None:
    args = _common.parser(__doc__, "optuna:tpe").parse_args()
    problem = _common.problem_of(args)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    names, lo, hi = problem.parameter_names, problem.lower_bounds, problem.upper_bounds
    with _common.run_of(args, problem) as run:
        def objective(trial: optuna.Trial) -> float:
            x = np.array([trial.suggest_float(n, l, h) for n, l, h in zip(names, lo, hi)])
            return run(x)

        study = optuna.create_study(sampler=optuna.samplers.TPESampler(seed=args.seed))
        study.optimize(objective, n_trials=args.budget)
    _common.report(run)


if __name__ == "__main__":
    main()
