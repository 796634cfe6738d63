#!/usr/bin/env python3
"""scipy.optimize.minimize (Nelder–Mead or Powell) restarted until the budget is spent: the
first start is the centre of the box, the next ones uniform random points (seeded); each
local run stops at scipy's default tolerances or after --restart-budget evaluations.

    PYTHONPATH=build/python python3 python/examples/scipy_minimize_restarts.py --method Nelder-Mead --out runs/py-nm-1
"""
import numpy as np
from scipy.optimize import minimize

import auvtune
import _common


def main() -> None:
    p = _common.parser(__doc__, "")
    p.add_argument("--method", choices=["Nelder-Mead", "Powell"], default="Nelder-Mead")
    p.add_argument("--restart-budget", type=int, default=200, help="evaluations of one local run at most")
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
                         options={"maxfev": min(run.remaining, args.restart_budget)})
                x0 = rng.uniform(lo, hi)
        except auvtune.BudgetExhausted:
            pass
    _common.report(run)


if __name__ == "__main__":
    main()
