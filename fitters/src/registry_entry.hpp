// How the registries fill a built-in descriptor's fit and with_options (internal).
#pragma once

#include <type_traits>

#include "arcid/fitters/registry.hpp"

namespace arcid::detail {

template <typename Fn>
struct FitOptions {
  static_assert(!std::is_same_v<Fn, Fn>,
                "a registry entry's fitter is `Result fit(Input, const Options&)`");
};
template <typename Result, typename Input, typename Options>
struct FitOptions<Result (*)(Input, const Options&)> {
  using type = Options;
};

// Options of `Result Fit(Input, const Options&)`.
template <auto Fit>
using OptionsOf = typename FitOptions<decltype(Fit)>::type;

// `entry` with its fit, bind(options), and its with_options starting from the same options, so
// the two cannot disagree. `bind(o)` returns the descriptor's fit with options o.
template <typename Method, typename Options, typename Bind>
Method with_bound_options(Method entry, const Options& options, Bind bind) {
  entry.fit = bind(options);
  entry.with_options = options_by_name<decltype(Method::fit)>(options, bind);
  return entry;
}

// The same for a fitter `Fit(input, options)` whose descriptor's fit takes the input alone.
template <auto Fit, typename Method>
Method with_bound_options(Method entry, const OptionsOf<Fit>& options = {}) {
  return with_bound_options(entry, options, [](const OptionsOf<Fit>& o) -> decltype(Method::fit) {
    return [o](const auto& input) { return Fit(input, o); };
  });
}

}  // namespace arcid::detail
