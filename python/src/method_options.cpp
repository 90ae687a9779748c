#include "method_options.hpp"

#include <string>
#include <utility>

#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/riemann.hpp"
#include "arcid/fitters/circle2/thomas.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"

namespace arcid::py_binding {
namespace {

// Takes the keyword arguments one field at a time; done() rejects whatever is left.
class OptionReader {
 public:
  OptionReader(std::string_view method, const py::dict& options)
      : method_(method), left_(py::dict(options)) {}

  template <typename T>
  void read(const char* name, T& field) {
    if (!left_.contains(name)) return;
    const py::object value = left_[name];
    try {
      field = value.cast<T>();
    } catch (const py::cast_error&) {
      throw py::type_error("option '" + std::string(name) + "' of method '" + method_ +
                           "' must be " + py::type_id<T>() + ", got " +
                           std::string(py::str(value.get_type().attr("__name__"))));
    }
    PyDict_DelItemString(left_.ptr(), name);
  }

  // An enum option given by name, from (name, value) pairs.
  template <typename E, std::size_t N>
  void read_enum(const char* name, E& field,
                 const std::array<std::pair<const char*, E>, N>& names) {
    std::string text;
    read(name, text);
    if (text.empty()) return;
    for (const auto& [n, v] : names) {
      if (text == n) {
        field = v;
        return;
      }
    }
    std::string allowed;
    for (const auto& entry : names)
      allowed += std::string(allowed.empty() ? "" : ", ") + entry.first;
    throw py::value_error("option '" + std::string(name) + "' of method '" + method_ +
                          "' must be one of " + allowed + ", got '" + text + "'");
  }

  void done() const {
    if (left_.empty()) return;
    std::string names;
    for (const auto& item : left_) {
      names += std::string(names.empty() ? "" : ", ") + std::string(py::str(item.first));
    }
    throw py::type_error("method '" + method_ + "' has no option(s) " + names);
  }

 private:
  std::string method_;
  py::dict left_;
};

constexpr std::array<std::pair<const char*, Circle2Start>, 4> kStarts{{
    {"hyper", Circle2Start::hyper},
    {"taubin", Circle2Start::taubin},
    {"kasa", Circle2Start::kasa},
    {"pratt", Circle2Start::pratt},
}};

// The start and stopping rule the geometric 2D fits share (Circle2LmOptions::gradient_tolerance).
template <typename Options>
void read_start_and_stopping(OptionReader& r, Options& o) {
  r.read_enum("start", o.start, kStarts);
  r.read("max_iterations", o.max_iterations);
  r.read("gradient_tolerance", o.gradient_tolerance);
}

template <typename Options, auto Fit>
Circle2FitFn bind(Options options) {
  return [options](Points2 points) { return Fit(points, options); };
}

}  // namespace

Circle2FitFn circle2_fit_with_options(const Circle2Method& method, const py::dict& options) {
  if (options.empty()) return method.fit;
  OptionReader r(method.name, options);
  // A registered variant ("landau:accelerated") starts from its own options, then takes the
  // keyword arguments like its base method.
  const std::string_view full = method.name;
  const std::string_view name = full.substr(0, full.find(':'));
  Circle2FitFn fit;
  if (name == "lm") {
    Circle2LmOptions o;
    if (full == "lm:kasa-start") o.start = Circle2Start::kasa;
    read_start_and_stopping(r, o);
    r.read("initial_lambda", o.initial_lambda);
    fit = bind<Circle2LmOptions, fit_circle_lm>(o);
  } else if (name == "chernov-lesort") {
    Circle2ChernovLesortOptions o;
    read_start_and_stopping(r, o);
    r.read("initial_lambda", o.initial_lambda);
    fit = bind<Circle2ChernovLesortOptions, fit_circle_chernov_lesort>(o);
  } else if (name == "trust-region") {
    Circle2TrustRegionOptions o;
    using S = Circle2TrustRegionOptions::Strategy;
    if (full == "trust-region:dogleg") o.strategy = S::dogleg;
    read_start_and_stopping(r, o);
    r.read_enum("strategy", o.strategy,
                std::array<std::pair<const char*, S>, 2>{
                    {{"levenberg_marquardt", S::levenberg_marquardt}, {"dogleg", S::dogleg}}});
    fit = bind<Circle2TrustRegionOptions, fit_circle_trust_region>(o);
  } else if (name == "landau") {
    Circle2LandauOptions o;
    o.accelerated = full == "landau:accelerated";
    read_start_and_stopping(r, o);
    r.read("accelerated", o.accelerated);
    fit = bind<Circle2LandauOptions, fit_circle_landau>(o);
  } else if (name == "karimaki") {
    Circle2KarimakiOptions o;
    r.read("correction", o.correction);
    r.read("noise_sigma", o.noise_sigma);
    fit = bind<Circle2KarimakiOptions, fit_circle_karimaki>(o);
  } else if (name == "riemann") {
    Circle2RiemannOptions o;
    r.read("weighted", o.weighted);
    r.read("mean_square_radius", o.mean_square_radius);
    fit = bind<Circle2RiemannOptions, fit_circle_riemann>(o);
  } else if (name == "thomas") {
    Circle2ThomasOptions o;
    r.read("raw_power_sums", o.raw_power_sums);
    fit = bind<Circle2ThomasOptions, fit_circle_thomas>(o);
  }
  r.done();  // hyper, kasa, pratt, taubin and methods added later take no options here
  return fit;
}

PlaneFitFn plane_fit_with_options(const PlaneMethod& method, const py::dict& options) {
  if (options.empty()) return method.fit;
  OptionReader r(method.name, options);
  PlaneFitFn fit;
  if (method.name == "lm") {
    PlaneLmOptions o;
    r.read("max_iterations", o.max_iterations);
    r.read("column_scaling", o.column_scaling);
    fit = [o](Points3 p) { return fit_plane_lm(p, o); };
  } else if (method.name == "tsvd-gn") {
    PlaneTsvdGnOptions o;
    r.read("max_iterations", o.max_iterations);
    r.read("column_scaling", o.column_scaling);
    r.read("relative_threshold", o.relative_threshold);
    fit = [o](Points3 p) { return fit_plane_tsvd_gn(p, o); };
  }
  r.done();
  return fit;
}

}  // namespace arcid::py_binding
