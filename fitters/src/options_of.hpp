// The options struct of a fitter, deduced from its signature (internal, for the registries).
#pragma once

#include <type_traits>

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

}  // namespace arcid::detail
