// The experiments from Python: their seeded trials (the exact data the study's methods see) and
// runs with built-in and Python methods side by side.
#include <deque>
#include <string>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/scenarios.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "python_method.hpp"

namespace arcid::py_binding {
namespace {

const exp::Experiment& experiment_or_raise(const std::string& name) {
  if (const exp::Experiment* e = exp::find_experiment(name)) return *e;
  std::string names;
  for (const auto& e : exp::experiments())
    names += (names.empty() ? "" : ", ") + std::string(e.name);
  throw py::value_error("unknown experiment '" + name + "'; one of: " + names);
}

void check_trials(std::int64_t trials, std::int64_t first) {
  if (trials < 0) throw py::value_error("trials must be >= 0");
  if (first < 0) throw py::value_error("first must be >= 0");
}

py::list experiments() {
  py::list out;
  for (const auto& e : exp::experiments()) {
    py::dict d;
    d["name"] = std::string(e.name);
    d["reproduces"] = std::string(e.reproduces);
    d["description"] = std::string(e.description);
    d["default_trials"] = e.default_trials;
    d["quick_trials"] = e.quick_trials;
    py::list scenarios;
    for (const auto& c : exp::circle2_cells(e.name, false)) scenarios.append(c.scenario.name);
    for (const auto& c : exp::ankle_cells(e.name)) scenarios.append(c.scenario.name);
    d["trial_scenarios"] = scenarios;
    out.append(d);
  }
  return out;
}

// Trials first..first+trials-1 of one cell, stacked: points (trials, n, 2) and the truths.
py::dict arc_cell_trials(const exp::Circle2Cell& cell, std::uint64_t seed, std::int64_t first,
                         std::int64_t trials) {
  const py::ssize_t n = cell.arc.n;
  py::array_t<double> points({static_cast<py::ssize_t>(trials), n, py::ssize_t{2}});
  py::array_t<double> true_points({static_cast<py::ssize_t>(trials), n, py::ssize_t{2}});
  py::array_t<double> centers({static_cast<py::ssize_t>(trials), py::ssize_t{2}});
  py::array_t<double> radii(trials);
  auto p = points.mutable_unchecked<3>();
  auto t = true_points.mutable_unchecked<3>();
  auto c = centers.mutable_unchecked<2>();
  auto r = radii.mutable_unchecked<1>();
  for (std::int64_t k = 0; k < trials; ++k) {
    const gen::Arc2Trial trial = exp::draw_circle2_trial(cell, seed, first + k);
    for (py::ssize_t j = 0; j < n; ++j) {
      for (int i = 0; i < 2; ++i) {
        p(k, j, i) = trial.points(i, j);
        t(k, j, i) = trial.true_points(i, j);
      }
    }
    c(k, 0) = trial.truth.center.x();
    c(k, 1) = trial.truth.center.y();
    r(k) = trial.truth.radius;
  }
  py::dict d;
  d["scenario"] = cell.scenario.name;
  d["sigma"] = cell.scenario.sigma;
  d["first"] = first;
  d["points"] = points;
  d["true_points"] = true_points;
  d["center"] = centers;
  d["radius"] = radii;
  return d;
}

py::list arc_trials(const std::string& experiment, std::int64_t trials, std::uint64_t seed,
                    bool quick, std::int64_t first) {
  experiment_or_raise(experiment);
  check_trials(trials, first);
  const auto cells = exp::circle2_cells(experiment, quick);
  if (cells.empty()) {
    throw py::value_error("'" + experiment +
                          "' draws no 2D arcs; arc_trials takes fitter-comparison or "
                          "noise-arc-sweep");
  }
  py::list out;
  for (const auto& cell : cells) out.append(arc_cell_trials(cell, seed, first, trials));
  return out;
}

py::dict arc3_dict(const gen::Arc3Trial& arc) {
  py::dict d;
  d["points"] = rows_array(arc.points);
  d["true_points"] = rows_array(arc.true_points);
  d["center"] = vector_array(arc.truth.center);
  d["normal"] = vector_array(arc.truth.normal);
  d["radius"] = arc.truth.radius;
  return d;
}

py::dict line_dict(const Axis3& axis) {
  py::dict d;
  d["point"] = vector_array(axis.point);
  d["direction"] = vector_array(axis.direction);
  return d;
}

py::list ankle_trials(const std::string& experiment, std::int64_t trials, std::uint64_t seed,
                      std::int64_t first) {
  experiment_or_raise(experiment);
  check_trials(trials, first);
  const auto cells = exp::ankle_cells(experiment);
  if (cells.empty()) {
    throw py::value_error("'" + experiment +
                          "' draws no ankle trials; ankle_trials takes identification-simulated "
                          "or identification-experimental");
  }
  py::list out;
  for (const auto& cell : cells) {
    py::list list;
    for (std::int64_t k = 0; k < trials; ++k) {
      const gen::AnkleTrial t = exp::draw_ankle_trial(cell, seed, first + k);
      py::dict d;
      d["trial"] = first + k;
      d["dp"] = arc3_dict(t.dp);
      d["ie"] = arc3_dict(t.ie);
      d["true_uaj"] = line_dict(t.true_uaj);
      d["true_stj"] = line_dict(t.true_stj);
      d["true_uaj_stj_a"] = t.true_uaj_to_stj.a;
      d["true_uaj_stj_alpha"] = t.true_uaj_to_stj.alpha;
      d["true_uaj_stj_angle_deg"] = t.true_uaj_stj_angle_deg;
      list.append(d);
    }
    py::dict scenario;
    scenario["scenario"] = cell.scenario.name;
    scenario["sigma"] = cell.sigma;
    scenario["trials"] = list;
    out.append(scenario);
  }
  return out;
}

// `methods`: registry names and (name, callable) pairs, in the order the study lists them.
void run(const std::string& experiment, const py::list& methods, std::int64_t trials,
         std::uint64_t seed, bool quick, const std::string& out, int threads) {
  const exp::Experiment& e = experiment_or_raise(experiment);
  check_trials(trials, 0);
  auto errors = std::make_shared<PythonErrors>();
  std::deque<std::string> names;  // the descriptors' names point into it
  std::vector<Circle2Method> set;
  for (const py::handle item : methods) {
    if (py::isinstance<py::str>(item)) {
      set.push_back(circle2_method(item.cast<std::string>()));
    } else {
      const auto pair = item.cast<py::tuple>();
      names.push_back(pair[0].cast<std::string>());
      set.push_back({names.back(), MethodFamily::iterative, 3, "Python method",
                     python_circle2_method(py::reinterpret_borrow<py::object>(pair[1]), errors)});
    }
    for (std::size_t k = 0; k + 1 < set.size(); ++k) {
      if (set[k].name == set.back().name) {
        throw py::value_error("method '" + std::string(set.back().name) + "' is listed twice");
      }
    }
  }
  exp::RunConfig cfg;
  cfg.trials = trials;
  cfg.seed = seed;
  cfg.threads = threads;
  cfg.out = out;
  cfg.quick = quick;
  cfg.progress = false;
  MethodSet method_set;
  if (!set.empty()) method_set.circle2 = set;
  {
    py::gil_scoped_release release;
    e.run(cfg, method_set, out);
  }
  errors->rethrow_first_error();
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("experiments", &experiments);
  m.def("arc_trials", &arc_trials, py::arg("experiment"), py::arg("trials"), py::arg("seed"),
        py::arg("quick"), py::arg("first"));
  m.def("ankle_trials", &ankle_trials, py::arg("experiment"), py::arg("trials"), py::arg("seed"),
        py::arg("first"));
  m.def("run", &run, py::arg("experiment"), py::arg("methods"), py::arg("trials"), py::arg("seed"),
        py::arg("quick"), py::arg("out"), py::arg("threads"));
}

}  // namespace arcid::py_binding
