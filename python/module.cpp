// The `auvtune` Python module: the suite's problems for any Python optimiser
// (docs/python.md). Only conversions live here — numpy arrays in and out, Python values to
// `--set` assignments, C++ exceptions to Python ones (std::invalid_argument → ValueError,
// BudgetExhausted → auvtune.BudgetExhausted, a RuntimeError) — the work is done by
// PythonProblem and PythonRun. Rollouts run with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "experiments/indices_io.hpp"
#include "experiments/run_store.hpp"
#include "problems/problem.hpp"
#include "python/python_problem.hpp"
#include "python/python_run.hpp"
#include "support/format.hpp"

namespace py = pybind11;
using auvtune::python::PythonProblem;
using auvtune::python::PythonRun;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Python's json.loads of a JSON text (nested dicts and lists of plain Python values).
py::object from_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// A 1-D array of the problem's dimension (shape checked by check_point; ndim here).
Eigen::VectorXd to_point(const PythonProblem& p, const py::object& x) {
  Array a;
  try {
    a = Array::ensure(x);
  } catch (const py::error_already_set&) {
    a = Array();
  }
  if (!a) throw std::invalid_argument(p.label() + ": x is not an array of numbers");
  if (a.ndim() != 1)
    throw std::invalid_argument(p.label() + ": x must be 1-D (one point of " + std::to_string(p.dimension()) +
                                " values), got " + std::to_string(a.ndim()) + "-D");
  Eigen::VectorXd v(a.shape(0));
  std::copy(a.data(), a.data() + a.shape(0), v.data());
  p.check_point(v.data(), v.size(), "x");
  return v;
}

std::string shape_text(const Array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

// The rows of an n×d array.
std::vector<Eigen::VectorXd> to_rows(const PythonProblem& p, const py::object& X) {
  Array a;
  try {
    a = Array::ensure(X);
  } catch (const py::error_already_set&) {
    a = Array();
  }
  if (!a) throw std::invalid_argument(p.label() + ": X is not an array of numbers");
  if (a.ndim() != 2 || a.shape(1) != p.dimension())
    throw std::invalid_argument(p.label() + ": X must be 2-D, n points × " + std::to_string(p.dimension()) +
                                " values, got shape " + shape_text(a));
  std::vector<Eigen::VectorXd> rows(static_cast<std::size_t>(a.shape(0)), Eigen::VectorXd(a.shape(1)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) std::copy(a.data(i, 0), a.data(i, 0) + a.shape(1), rows[i].data());
  return rows;
}

py::array_t<double> to_array(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}
py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// A Python value as the text of a `--set key=value` assignment.
std::string assignment(const std::string& key, const py::handle& value, const std::string& id) {
  std::string text;
  if (py::isinstance<py::bool_>(value)) text = value.cast<bool>() ? "true" : "false";
  else if (py::isinstance<py::int_>(value)) text = py::str(value);
  else if (py::isinstance<py::float_>(value)) text = auvtune::format_double(value.cast<double>());
  else if (py::isinstance<py::str>(value)) text = value.cast<std::string>();
  else
    throw std::invalid_argument("auvtune.Problem('" + id + "'): override " + key + " = " +
                                std::string(py::repr(value)) + " must be a bool, int, float or str");
  return key + "=" + text;
}

std::shared_ptr<PythonProblem> make_problem(const std::string& id, int instance, const py::object& overrides,
                                            const py::kwargs& keys) {
  std::vector<std::string> list;
  if (!overrides.is_none()) {
    if (!py::isinstance<py::dict>(overrides))
      throw std::invalid_argument("auvtune.Problem('" + id + "'): overrides must be a dict {key: value}, got " +
                                  std::string(py::repr(overrides)));
    for (const auto& [k, v] : overrides.cast<py::dict>()) list.push_back(assignment(py::str(k), v, id));
  }
  for (const auto& [k, v] : keys) list.push_back(assignment(py::str(k), v, id));
  return std::make_shared<PythonProblem>(id, instance, list);
}

// The trace of one rollout as named numpy arrays (columns documented in docs/python.md).
py::dict trace_arrays(const auvtune::Trace& trace) {
  const py::ssize_t n = static_cast<py::ssize_t>(trace.size());
  auto matrix = [n](int columns) { return py::array_t<double>({n, static_cast<py::ssize_t>(columns)}); };
  py::array_t<double> time_s(n);
  py::array_t<double> states = matrix(6), reference = matrix(3), tau = matrix(3), surface = matrix(3), lambda = matrix(3),
                      k = matrix(3);
  auto t = time_s.mutable_unchecked<1>();
  auto st = states.mutable_unchecked<2>();
  auto re = reference.mutable_unchecked<2>(), ta = tau.mutable_unchecked<2>(), su = surface.mutable_unchecked<2>(),
       la = lambda.mutable_unchecked<2>(), kk = k.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auvtune::TraceRow& row = trace[static_cast<std::size_t>(i)];
    t(i) = row.t_s;
    for (int c = 0; c < 3; ++c) {
      st(i, c) = row.pose[c];
      st(i, 3 + c) = row.nu[c];
      re(i, c) = row.pose_ref[c];
      ta(i, c) = row.tau[c];
      su(i, c) = row.surface[c];
      la(i, c) = row.lambda[c];
      kk(i, c) = row.k[c];
    }
  }
  py::dict d;
  d["time_s"] = time_s;
  d["states"] = states;
  d["state_names"] = std::vector<std::string>{"x_m", "y_m", "psi_rad", "u_mps", "v_mps", "r_radps"};
  d["reference"] = reference;
  d["reference_names"] = std::vector<std::string>{"x_ref_m", "y_ref_m", "psi_ref_rad"};
  d["tau"] = tau;
  d["tau_names"] = std::vector<std::string>{"tau_surge_N", "tau_sway_N", "tau_yaw_Nm"};
  d["surface"] = surface;
  d["lambda"] = lambda;
  d["k"] = k;
  return d;
}

py::dict validated_dict(const auvtune::tuners::ValidatedCost& v) {
  py::dict d;
  d["mean"] = v.mean;
  d["stddev"] = v.stddev;
  d["min"] = v.min;
  d["max"] = v.max;
  d["values"] = v.values;
  return d;
}

py::dict trace_of_run(const PythonRun& run) {
  const auto& trace = run.trace();
  const py::ssize_t n = static_cast<py::ssize_t>(trace.size()), d = run.problem().dimension();
  py::array_t<int> eval(n);
  py::array_t<double> wall(n), value(n), best(n), theta({n, d});
  auto th = theta.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& row = trace[static_cast<std::size_t>(i)];
    eval.mutable_data()[i] = row.eval;
    wall.mutable_data()[i] = row.wall_time_s;
    value.mutable_data()[i] = row.value;
    best.mutable_data()[i] = row.best_so_far;
    for (py::ssize_t j = 0; j < d; ++j) th(i, j) = row.theta[j];
  }
  py::dict out;
  out["eval"] = eval;
  out["wall_time_s"] = wall;
  out["value"] = value;
  out["best_so_far"] = best;
  out["x"] = theta;
  return out;
}

}  // namespace

PYBIND11_MODULE(auvtune, m) {
  m.doc() = "The auvtune benchmark problems (3-DOF AUV controller tuning) for Python optimisers; docs/python.md";
  m.attr("__version__") = AUVTUNE_VERSION;
  py::register_exception<auvtune::python::BudgetExhausted>(m, "BudgetExhausted", PyExc_RuntimeError);

  m.def("suites", &auvtune::suite_names, "The names of the benchmark suites (suites/*.toml), sorted.");
  m.def(
      "problems",
      [](const py::object& suite) {
        std::vector<std::string> names =
            suite.is_none() ? auvtune::suite_names() : std::vector<std::string>{suite.cast<std::string>()};
        std::vector<std::string> ids;
        for (const std::string& s : names)
          for (const auvtune::Problem& p : auvtune::suite_problems(s)) ids.push_back(p.id);
        return ids;
      },
      py::arg("suite") = "paper",
      "The problem ids ('<suite>/<family>') of one suite, in the suite's order; suite=None: of every suite.");
  m.def("default_threads", &auvtune::python::default_threads, "The number of cores: evaluate_batch's default.");

  py::class_<PythonProblem, std::shared_ptr<PythonProblem>>(m, "Problem",
                                                            "A benchmark problem: O(θ) of one closed-loop rollout")
      .def(py::init(&make_problem), py::arg("id"), py::arg("instance") = 1, py::arg("overrides") = py::none(),
           "Problem(id, instance=1, overrides=None, **keys): keys and overrides are scenario keys as for `--set`.")
      .def_property_readonly("id", [](const PythonProblem& p) { return p.problem().id; })
      .def_property_readonly("suite", [](const PythonProblem& p) { return p.problem().suite; })
      .def_property_readonly("controller", [](const PythonProblem& p) { return auvtune::family_name(p.problem().family); })
      .def_property_readonly("instance", [](const PythonProblem& p) { return p.problem().instance; })
      .def_property_readonly("description", [](const PythonProblem& p) { return p.problem().description; })
      .def_property_readonly("overrides", &PythonProblem::overrides)
      .def_property_readonly("dimension", &PythonProblem::dimension)
      .def_property_readonly("lower_bounds", [](const PythonProblem& p) { return to_array(p.problem().parameters.lower); })
      .def_property_readonly("upper_bounds", [](const PythonProblem& p) { return to_array(p.problem().parameters.upper); })
      .def_property_readonly("parameter_names", [](const PythonProblem& p) { return p.problem().parameters.names; })
      .def_property_readonly("scenario",
                             [](const PythonProblem& p) { return from_json(auvtune::scenario_to_json(p.problem().scenario).dump()); })
      .def(
          "__call__",
          [](const PythonProblem& p, const py::object& x) {
            const Eigen::VectorXd v = to_point(p, x);
            py::gil_scoped_release release;
            return p.evaluate(v);
          },
          py::arg("x"), "O(x): the objective every auvtune tuner minimises.")
      .def(
          "evaluate_batch",
          [](const PythonProblem& p, const py::object& X, const py::object& threads) {
            const std::vector<Eigen::VectorXd> rows = to_rows(p, X);
            const int t = threads.is_none() ? auvtune::python::default_threads() : threads.cast<int>();
            std::vector<double> values;
            {
              py::gil_scoped_release release;
              values = p.evaluate_batch(rows, t);
            }
            return to_array(values);
          },
          py::arg("X"), py::arg("threads") = py::none(),
          "O of each row of an n×d array (SIMD lanes over `threads` threads; each value equals p(row) exactly).")
      .def(
          "validate",
          [](const PythonProblem& p, const py::object& x) {
            const Eigen::VectorXd v = to_point(p, x);
            auvtune::tuners::ValidatedCost c;
            {
              py::gil_scoped_release release;
              c = p.validate(v);
            }
            return validated_dict(c);
          },
          py::arg("x"), "The validated cost (mean, stddev, min, max, values), as in tune's summary.json.")
      .def(
          "simulate",
          [](const PythonProblem& p, const py::object& x, int trace_every) {
            const Eigen::VectorXd v = to_point(p, x);
            auvtune::Trace trace;
            auvtune::Indices<double> r;
            {
              py::gil_scoped_release release;
              r = p.simulate(v, &trace, trace_every);
            }
            nlohmann::json j;
            j["controller"] = auvtune::family_name(p.problem().family);
            j["problem"] = p.problem().id;
            j["instance"] = p.problem().instance;
            j["params"] = std::vector<double>(v.data(), v.data() + v.size());
            j.update(auvtune::indices_to_json(r));
            py::dict d = from_json(j.dump());
            d["trace"] = trace_arrays(trace);
            return d;
          },
          py::arg("x"), py::arg("trace_every") = 1,
          "One rollout: the indices of `auvtune simulate --json` and the trace as numpy arrays.")
      .def("__repr__", [](const PythonProblem& p) { return p.label(); });

  py::class_<PythonRun>(m, "Run", "A budgeted, traced run of a Python optimiser; close() writes a tune-style run directory")
      .def(py::init([](std::shared_ptr<PythonProblem> problem, int budget, const std::string& out_dir,
                       const std::string& algorithm, const py::int_& seed, const py::object& threads, bool validate,
                       bool force) {
             auvtune::python::RunOptions o;
             o.budget = budget;
             o.out_dir = out_dir;
             o.algorithm = algorithm;
             if (seed < py::int_(0) || seed.attr("bit_length")().cast<int>() > 64)
               throw std::invalid_argument("auvtune.Run: seed = " + py::str(static_cast<const py::object&>(seed)).cast<std::string>() +
                                           " must be an integer in [0, 2^64)");
             o.seed = seed.cast<std::uint64_t>();
             o.threads = threads.is_none() ? auvtune::python::default_threads() : threads.cast<int>();
             o.validate = validate;
             o.force = force;
             return std::make_unique<PythonRun>(std::move(problem), std::move(o));
           }),
           py::arg("problem"), py::arg("budget"), py::arg("out_dir"), py::arg("algorithm") = "python",
           py::arg("seed") = 0, py::arg("threads") = py::none(), py::arg("validate") = true, py::arg("force") = false)
      .def(
          "__call__",
          [](PythonRun& r, const py::object& x) {
            const Eigen::VectorXd v = to_point(r.problem(), x);
            py::gil_scoped_release release;
            return r.evaluate(v);
          },
          py::arg("x"))
      .def(
          "evaluate_batch",
          [](PythonRun& r, const py::object& X) {
            const std::vector<Eigen::VectorXd> rows = to_rows(r.problem(), X);
            std::vector<double> values;
            {
              py::gil_scoped_release release;
              values = r.evaluate_batch(rows);
            }
            return to_array(values);
          },
          py::arg("X"))
      .def_property_readonly("problem", [](const PythonRun& r) { return r.problem().problem().id; })
      .def_property_readonly("algorithm", [](const PythonRun& r) { return r.options().algorithm; })
      .def_property_readonly("seed", [](const PythonRun& r) { return r.options().seed; })
      .def_property_readonly("budget", [](const PythonRun& r) { return r.options().budget; })
      .def_property_readonly("out_dir", [](const PythonRun& r) { return r.options().out_dir.string(); })
      .def_property_readonly("evaluations", &PythonRun::evaluations)
      .def_property_readonly("remaining", &PythonRun::remaining)
      .def_property_readonly("closed", &PythonRun::closed)
      .def_property_readonly("best_value",
                             [](const PythonRun& r) { return r.has_best() ? r.best_value() : std::numeric_limits<double>::infinity(); })
      .def_property_readonly("best_x", [](const PythonRun& r) -> py::object {
        if (!r.has_best()) return py::none();
        return to_array(r.best_x());
      })
      .def_property_readonly("trace", &trace_of_run)
      .def(
          "close",
          [](PythonRun& r) {
            std::string text;
            {
              py::gil_scoped_release release;
              text = r.close(true);
            }
            return from_json(text);
          },
          "Validates the best point and writes out_dir (summary.json, trace.csv); returns the summary as a dict.")
      .def("__enter__", [](PythonRun& r) -> PythonRun& { return r; }, py::return_value_policy::reference)
      .def("__exit__", [](PythonRun& r, const py::object& type, const py::object&, const py::object&) {
        // Written on a clean exit and after BudgetExhausted; not after any other exception.
        const bool ok =
            type.is_none() || py::module_::import("builtins")
                                  .attr("issubclass")(type, py::module_::import("auvtune").attr("BudgetExhausted"))
                                  .cast<bool>();
        if (!r.closed() && ok && r.evaluations() > 0) {
          py::gil_scoped_release release;
          r.close(true);
        }
        return false;
      })
      .def("__repr__", [](const PythonRun& r) {
        return "auvtune.Run(" + r.problem().label() + ", budget=" + std::to_string(r.options().budget) + ", algorithm='" +
               r.options().algorithm + "', seed=" + std::to_string(r.options().seed) + ", evaluations=" +
               std::to_string(r.evaluations()) + ")";
      });
}
