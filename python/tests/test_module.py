"""The auvtune Python module: the same objective as the CLI bit for bit, batch = rows, the
budget, the errors, and runs that `compare --include` ranks."""
import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import auvtune
from conftest import SOURCE_DIR

H = {"horizon": 2}  # short rollouts: the tests check equalities, not tuning quality


def points(problem, n, seed):
    return np.random.default_rng(seed).uniform(problem.lower_bounds, problem.upper_bounds, size=(n, problem.dimension))


def as_params(x):
    return ",".join(repr(float(v)) for v in x)  # repr: the shortest text that reads back to the same double


def test_suites_and_problems_list_what_the_cli_lists(cli):
    listed = cli.json("problems", "--json")
    ids = [p["id"] for p in (listed if isinstance(listed, list) else listed["problems"])]
    assert auvtune.problems(None) == ids
    assert set(auvtune.suites()) == {i.split("/")[0] for i in ids}
    assert auvtune.problems("paper") == [i for i in ids if i.startswith("paper/")]


@pytest.mark.parametrize("pid", auvtune.problems("paper") + ["realistic/smc"])
def test_objective_equals_cli_simulate_bit_for_bit(cli, pid):
    p = auvtune.Problem(pid, 2 if pid.startswith("realistic") else 1, **H)
    for x in points(p, 2, 7):
        got = cli.json("simulate", "--problem", pid, "--instance", p.instance, "--set", "horizon=2",
                       "--params", as_params(x), "--json")
        assert p(x) == got["objective"]
        sim = p.simulate(x)
        assert sim["objective"] == got["objective"] and sim["indices"] == got["indices"]
        assert sim["control_effort"] == got["control_effort"] and sim["chattering"] == got["chattering"]


def test_bounds_and_names_are_the_problems():
    p = auvtune.Problem("paper/smc")
    assert p.dimension == 6 == len(p.parameter_names) == len(p.lower_bounds) == len(p.upper_bounds)
    assert p.parameter_names[0] == "lambda_x" and np.all(p.lower_bounds < p.upper_bounds)
    assert isinstance(p.lower_bounds, np.ndarray) and p.lower_bounds.dtype == np.float64


def test_evaluate_batch_equals_row_by_row_exactly_for_any_thread_count():
    p = auvtune.Problem("paper/fsmc", **H)
    X = points(p, 11, 3)  # not a multiple of the SIMD lane count
    rows = np.array([p(x) for x in X])
    for threads in (1, 2, 3):
        assert np.array_equal(p.evaluate_batch(X, threads=threads), rows)
    assert p.evaluate_batch(np.empty((0, p.dimension))).shape == (0,)


def test_validate_equals_tunes_validated_cost(cli, tmp_path):
    # A local tuner with budget 1 evaluates only its start point, so tune's validated cost
    # is that of x0: the same 13 rollouts Problem.validate runs.
    p = auvtune.Problem("paper/smc", **H)
    x = points(p, 1, 5)[0]
    s = cli.json("tune", "--problem", "paper/smc", "--set", "horizon=2", "--tuner", "nlopt:LN_NELDERMEAD",
                 "--budget", 1, "--x0", as_params(x), "--json", "--quiet")
    v = p.validate(x)
    assert [v[k] for k in ("mean", "stddev", "min", "max")] == [s["validated"][k] for k in ("mean", "stddev", "min", "max")]
    assert v["values"] == s["validated"]["values"]


def test_simulate_returns_the_trace_as_arrays():
    p = auvtune.Problem("paper/smc", **H)
    s = p.simulate((p.lower_bounds + p.upper_bounds) / 2, trace_every=10)
    t = s["trace"]
    n = len(t["time_s"])
    assert t["states"].shape == (n, 6) and t["reference"].shape == (n, 3) and t["tau"].shape == (n, 3)
    assert t["time_s"][0] == 0.0 and math.isclose(t["time_s"][-1], 2.0)
    assert s["steps_completed"] == round(2.0 / p.scenario["step_s"])


def test_overrides_as_keywords_or_dict_are_the_same_scenario():
    a = auvtune.Problem("paper/smc", horizon=2, overrides={"disturbance.level": 50})
    b = auvtune.Problem("paper/smc", overrides={"simulation.horizon": 2.0, "disturbance.level": 50})
    assert a.scenario == b.scenario and a.scenario["disturbance"]["level"] == 50
    x = points(a, 1, 1)[0]
    assert a(x) == b(x)


BAD = [
    ("wrong length", lambda p: p(np.ones(3)), "x has 3 values"),
    ("2-D point", lambda p: p(np.ones((2, 6))), "x must be 1-D"),
    ("NaN", lambda p: p(np.r_[np.nan, p.lower_bounds[1:]]), "nan is not a finite number"),
    ("out of bounds", lambda p: p(p.upper_bounds + 1), "is outside its bounds"),
    ("batch shape", lambda p: p.evaluate_batch(np.ones((4, 5))), "X must be 2-D"),
    ("batch NaN", lambda p: p.evaluate_batch(np.vstack([p.lower_bounds, np.full(6, np.nan)])), "X[1][0]"),
    ("threads", lambda p: p.evaluate_batch(np.ones((1, 6)), threads=0), "threads = 0"),
    ("not numbers", lambda p: p(["a"] * 6), "not an array of numbers"),
    ("unknown key", lambda p: auvtune.Problem("paper/smc", no_such_key=1), "no_such_key"),
    ("unknown family", lambda p: auvtune.Problem("paper/nope"), "paper/nope"),
    ("unknown suite", lambda p: auvtune.Problem("nosuite/smc"), "nosuite"),
    ("instance", lambda p: auvtune.Problem("paper/smc", instance=1000), "instance"),
    ("override type", lambda p: auvtune.Problem("paper/smc", horizon=[1]), "horizon"),
]


@pytest.mark.parametrize("name,call,words", BAD, ids=[b[0] for b in BAD])
def test_bad_input_raises_value_error_naming_problem_and_value(name, call, words):
    p = auvtune.Problem("paper/smc", **H)
    with pytest.raises(ValueError) as e:
        call(p)
    assert words in str(e.value)
    assert "auvtune.Problem('paper/" in str(e.value) or "nosuite" in str(e.value)


def test_unknown_suite_listing_raises_value_error():
    with pytest.raises(ValueError, match="nosuite"):
        auvtune.problems("nosuite")


def test_budget_is_enforced_and_the_run_written(tmp_path):
    p = auvtune.Problem("paper/smc", **H)
    X = points(p, 6, 2)
    out = tmp_path / "run"
    with auvtune.Run(p, 5, str(out), algorithm="test:rows", seed=3, threads=2) as run:
        assert list(run.evaluate_batch(X[:3])) == [p(x) for x in X[:3]]
        with pytest.raises(auvtune.BudgetExhausted):
            run.evaluate_batch(X[3:6])  # 3 do not fit in 2: nothing is evaluated
        assert run.evaluations == 3 and run.remaining == 2
        run(X[3]); run(X[4])
        with pytest.raises(auvtune.BudgetExhausted) as e:
            run(X[5])
        assert isinstance(e.value, RuntimeError) and "budget of 5" in str(e.value)
        with pytest.raises(ValueError):
            run(np.full(6, np.nan))  # a bad point is an error, not an evaluation
    s = json.loads((out / "summary.json").read_text())
    assert s["evaluations_used"] == 5 and s["budget"] == 5 and s["tuner"] == "test:rows" and s["seed"] == 3
    assert s["termination_reason"] == "budget exhausted"
    values = [p(x) for x in X[:5]]
    assert s["best_cost"] == min(values) and s["validated"]["mean"] == p.validate(run.best_x)["mean"]
    trace = (out / "trace.csv").read_text().splitlines()
    assert trace[0].startswith("eval,wall_time_s,value,best_so_far,theta_0") and len(trace) == 6
    assert [float(line.split(",")[2]) for line in trace[1:]] == values
    assert list(run.trace["value"]) == values


def test_run_refuses_bad_settings(tmp_path):
    p = auvtune.Problem("paper/smc", **H)
    for kwargs, words in [({"budget": 0}, "budget = 0"), ({"algorithm": "pso"}, "one of auvtune's tuners"),
                          ({"algorithm": "a b"}, "may hold only"), ({"seed": -1}, "seed = -1")]:
        args = {"budget": 5, "out_dir": str(tmp_path / "r"), **kwargs}
        with pytest.raises(ValueError, match=words):
            auvtune.Run(p, **args)
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="not empty"):
        auvtune.Run(p, 5, str(tmp_path / "full"))
    with pytest.raises(ValueError, match="notes.txt"):
        auvtune.Run(p, 5, str(tmp_path / "full"), force=True)


def test_run_not_written_after_an_unrelated_exception(tmp_path):
    p = auvtune.Problem("paper/smc", **H)
    with pytest.raises(KeyError):
        with auvtune.Run(p, 5, str(tmp_path / "r"), algorithm="test:err") as run:
            run(p.lower_bounds)
            raise KeyError("optimiser bug")
    assert not (tmp_path / "r" / "summary.json").exists()


def test_compare_includes_python_runs(cli, tmp_path):
    p = auvtune.Problem("paper/smc", **H)
    for seed in (1, 2):
        with auvtune.Run(p, 30, str(tmp_path / f"py-{seed}"), algorithm="py:rows", seed=seed) as run:
            run.evaluate_batch(points(p, 30, seed))
    cli("compare", "--controllers", "smc", "--tuners", "random_search", "--seeds", 2, "--budget", 30,
        "--set", "horizon=2", "--threads", 2, "--no-plots", "--quiet", "--out", tmp_path / "cmp",
        "--include", tmp_path / "py-1", "--include", tmp_path / "py-2")
    md = (tmp_path / "cmp" / "compare.md").read_text()
    assert "`py:rows`" in md and "| py:rows | 2 |" in md
    assert (tmp_path / "cmp" / "runs" / "smc" / "py_rows" / "seed-2" / "summary.json").exists()
    assert (tmp_path / "cmp" / "ioh" / "py_rows").is_dir()
    # The report is rebuilt from disk without --include: compare.json remembers the included tuner.
    cli("compare", "--controllers", "smc", "--tuners", "random_search", "--seeds", 2, "--budget", 30,
        "--set", "horizon=2", "--no-plots", "--quiet", "--out", tmp_path / "cmp", "--report-only")
    assert "`py:rows`" in (tmp_path / "cmp" / "compare.md").read_text()
    # Another budget than the tournament's: refused, exit 2, naming the field.
    bad = cli("compare", "--controllers", "smc", "--tuners", "random_search", "--seeds", 2, "--budget", 40,
              "--set", "horizon=2", "--no-plots", "--quiet", "--out", tmp_path / "cmp2",
              "--include", tmp_path / "py-1", check=False)
    assert bad.returncode == 2 and "budget" in bad.stderr


EXAMPLES = [["scipy_de.py"], ["scipy_minimize_restarts.py", "--method", "Nelder-Mead"],
            ["scipy_minimize_restarts.py", "--method", "Powell"], ["optuna_tpe.py"]]


@pytest.mark.parametrize("example", EXAMPLES, ids=["de", "nelder_mead", "powell", "tpe"])
def test_examples_run_and_write_a_run(example, tmp_path):
    out = tmp_path / "run"
    script = SOURCE_DIR / "python" / "examples" / example[0]
    subprocess.run([sys.executable, str(script), *example[1:], "--budget", "60", "--seed", "2", "--set", "horizon=2",
                    "--threads", "2", "--out", str(out)], check=True, capture_output=True, text=True)
    s = json.loads((out / "summary.json").read_text())
    assert s["evaluations_used"] == 60 and s["budget"] == 60 and s["seed"] == 2
