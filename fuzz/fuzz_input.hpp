// Turns a fuzzer's byte string into a point set, for the fitter targets.
//
// The first byte picks the decoding, so one corpus explores both regimes that matter:
//   even: raw IEEE doubles (8 bytes each): NaN, Inf, subnormals, 1e±300 — the bad-input paths;
//   odd:  int16 pairs scaled by 2^-8 (coordinates in [-128, 128) on a 1/256 grid) — small
//         integer-like sets that reach the fitters' numerical paths: duplicates, collinear
//         triples, near-degenerate arcs.
// The point count is capped so one run stays in microseconds and the fuzzer explores widely.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace arcid::fuzz {

inline constexpr int kMaxPoints = 64;

template <int Dim>
Eigen::Matrix<double, Dim, Eigen::Dynamic> decode_points(const std::uint8_t* data,
                                                         std::size_t size) {
  using Points = Eigen::Matrix<double, Dim, Eigen::Dynamic>;
  if (size == 0) return Points(Dim, 0);
  const bool raw = (data[0] % 2) == 0;
  ++data;
  --size;
  const std::size_t bytes_per_value = raw ? sizeof(double) : sizeof(std::int16_t);
  const auto n =
      static_cast<Eigen::Index>(std::min<std::size_t>(size / (bytes_per_value * Dim), kMaxPoints));
  Points points(Dim, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int i = 0; i < Dim; ++i) {
      const std::uint8_t* at = data + (j * Dim + i) * bytes_per_value;
      if (raw) {
        double value;
        std::memcpy(&value, at, sizeof value);
        points(i, j) = value;
      } else {
        std::int16_t value;
        std::memcpy(&value, at, sizeof value);
        points(i, j) = static_cast<double>(value) / 256.0;
      }
    }
  }
  return points;
}

// libFuzzer reports a crash on abort(); these properties are what "a clear status, never a
// silent NaN" means for a fitter's output.
[[noreturn]] inline void property_failed() { __builtin_trap(); }

inline void require(bool property) {
  if (!property) property_failed();
}

}  // namespace arcid::fuzz
