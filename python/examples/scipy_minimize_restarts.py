#!/usr/bin/env python3
"""scipy.optimize.minimize (Nelder–Mead or Powell) restarted until the budget is spent: the
first start is the centre of the box, the next ones uniform random points (seeded).

    PYTHONPATH=build/python python3 python/examples/scipy_minimize_restarts.py --method Nelder-Mead --out runs/py-nm-1
"""
import numpy as np
from scipy.optimize import minimize

import auvtune
import _common


def main() -> None:
    p = _common.parser(__doc__, "")
    p.add_argument("--method", choices=["Nelder-Mead", "Powell"], default="Nelder-Mead")
    args = p.parse_args()
    if not args.algorithm:
        args.algorithm = "scipy:" + ("nelder_mead" if args.method == "Nelder-Mead" else "powell") + "_restarts"
    problem = _common.problem_of(args)
    lo, hi = problem.lower_bounds, problem.upper_bounds
    rng = np.random.default_rng(args.seed)
    with _common.run_of(args, problem) as run:
        # minimize keeps to the bounds up to round-off; the clamp makes sure (as the C++
        # tuners' wrapper projects every point into the box).
        def f(x: np.ndarray) -> float:
            return run(np.clip(x, lo, hi))

        x0 = (lo + hi) / 2
        try:
            while run.remaining > 0:
                minimize(f, x0, method=args.method, bounds=list(zip(lo, hi)),
                         options={"maxfev": run.remaining, "xatol": 1e-8, "fatol": 1e-10}
                         if args.method == "Nelder-Mead" else {"maxfev": run.remaining, "xtol": 1e-8, "ftol": 1e-10})
                x0 = rng.uniform(lo, hi)
        except auvtune.BudgetExhausted:
            pass
    _common.report(run)


if __name__ == "__main__":
    main()
