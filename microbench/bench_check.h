// Every benchmark checks its result once, outside the timed loop, against a reference; a failed
// check marks the run as an error (SkipWithError) and makes the whole binary fail (main.cc), so
// no figure is reported for wrong or dead code (the count is kept by run_reporter.h).
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace flipnet::microbench {

// Float results against a double reference, over max(1, |reference|).
constexpr double kTolerance = 1e-4;

template <typename Got, typename Expected>
double worst_error(const Got* got, const Expected* expected, size_t count) {
  double worst = 0.0;
  for (size_t i = 0; i < count; ++i) {
    const double e = static_cast<double>(expected[i]);
    const double error = std::fabs(static_cast<double>(got[i]) - e) / std::fmax(1.0, std::fabs(e));
    worst = std::isnan(error) ? INFINITY : std::fmax(worst, error);
  }
  return worst;
}

// W x + b in double for a row-major W (rows x cols): what the dense benchmarks check against.
template <typename Weights, typename Bias, typename Input>
std::vector<double> affine_in_double(const Weights& weight, const Bias& bias, uint32_t rows,
                                     uint32_t cols, const Input& x) {
  std::vector<double> result(rows);
  for (uint32_t r = 0; r < rows; ++r) {
    double sum = bias[r];
    for (uint32_t c = 0; c < cols; ++c)
      sum += static_cast<double>(weight[size_t{r} * cols + c]) * static_cast<double>(x[c]);
    result[r] = sum;
  }
  return result;
}

inline bool finite_and_nonzero(const float* values, size_t count) {
  bool nonzero = false;
  for (size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
    nonzero = nonzero || values[i] != 0.0f;
  }
  return nonzero;
}

// False (and the run marked as an error) unless `ok`.
inline bool verified(benchmark::State& state, bool ok, const std::string& what) {
  if (!ok) state.SkipWithError(("check failed: " + what).c_str());
  return ok;
}

inline bool within_tolerance(benchmark::State& state, double worst, const std::string& what) {
  char message[64];
  std::snprintf(message, sizeof message, " off by %.3g (tolerance %.0e)", worst, kTolerance);
  return verified(state, worst <= kTolerance, what + message);
}

}  // namespace flipnet::microbench
