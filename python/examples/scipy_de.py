#!/usr/bin/env python3
"""scipy's differential evolution on an auvtune problem, the population evaluated in one
batched call per generation (vectorized=True → Run.evaluate_batch: SIMD lanes, all cores).

    PYTHONPATH=build/python python3 python/examples/scipy_de.py --budget 1000 --seed 1 --out runs/py-de-1
"""
import numpy as np
from scipy.optimize import differential_evolution

import auvtune
import _common


def main() -> None:
    args = _common.parser(__doc__, "scipy:differential_evolution").parse_args()
    problem = _common.problem_of(args)
    with _common.run_of(args, problem) as run:
        def batch(xs: np.ndarray) -> np.ndarray:
            # scipy passes the population as d × S; the last generation may not fit: the
            # points past the budget are not evaluated (inf) and the next call stops DE.
            points = np.ascontiguousarray(xs.T)
            values = np.full(len(points), np.inf)
            fit = min(len(points), run.remaining)
            if fit == 0:
                raise auvtune.BudgetExhausted("budget spent")
            values[:fit] = run.evaluate_batch(points[:fit])
            return values

        try:
            differential_evolution(batch, list(zip(problem.lower_bounds, problem.upper_bounds)), vectorized=True,
                                   updating="deferred", polish=False, maxiter=10**6, tol=0, seed=args.seed)
        except auvtune.BudgetExhausted:
            pass
    _common.report(run)


if __name__ == "__main__":
    main()
