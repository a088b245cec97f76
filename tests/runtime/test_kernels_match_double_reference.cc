// Every kernel set this CPU runs (portable, and AVX2 / AVX-512 where present) against the same
// computation in double: the dense products on row-major and panel-packed weights over shapes
// that exercise every remainder path, the split complex multiply-add, and the vectorized GELU
// against erf. And the inverse FFT folded into a layer equals the layer after RealFft::inverse.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "runtime/arena.h"
#include "runtime/inverse_fft_fold.h"
#include "runtime/kernels/kernel_set.h"
#include "runtime/packed_layer.h"
#include "runtime/real_fft.h"

using flipnet::kernels::KernelSet;

namespace {

std::vector<const KernelSet*> kernel_sets() {
  const KernelSet* sets[8];
  const uint32_t count = flipnet::kernels::available_kernel_sets(sets, 8);
  return std::vector<const KernelSet*>(sets, sets + count);
}

std::vector<float> random_values(size_t count, uint32_t seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<float> values(count);
  for (float& v : values) v = uniform(generator);
  return values;
}

// y = W x + b in double, and the scale of its rounding error (sum |w x| + |b|).
void reference_product(const std::vector<float>& w, const std::vector<float>& b, uint32_t rows,
                       uint32_t cols, const std::vector<float>& x, std::vector<double>* y,
                       std::vector<double>* scale) {
  y->assign(rows, 0.0);
  scale->assign(rows, 0.0);
  for (uint32_t r = 0; r < rows; ++r) {
    double sum = b[r], magnitude = std::fabs(b[r]);
    for (uint32_t c = 0; c < cols; ++c) {
      sum += double{w[size_t{r} * cols + c]} * x[c];
      magnitude += std::fabs(double{w[size_t{r} * cols + c]} * x[c]);
    }
    (*y)[r] = sum;
    (*scale)[r] = magnitude;
  }
}

double gelu(double x) {
  return 0.5 * x * (1.0 + std::erf(x / std::sqrt(2.0)));
}

}  // namespace

TEST_CASE("the portable kernel set is always there and the best one is among the available",
          "[kernels]") {
  const auto sets = kernel_sets();
  REQUIRE(!sets.empty());
  CHECK(sets[0] == &flipnet::kernels::portable_kernels());
  bool found = false;
  for (const KernelSet* set : sets) found = found || set == &flipnet::kernels::best_kernels();
  CHECK(found);
}

TEST_CASE("dense products on row-major and on packed weights match double for every shape",
          "[kernels]") {
  const uint32_t row_counts[] = {1, 2, 3, 4, 5, 7, 8, 13, 17, 64};
  const uint32_t col_counts[] = {1, 2, 3, 5, 8, 10, 15, 16, 17, 31, 32, 33, 63, 70, 256};
  for (const KernelSet* set : kernel_sets()) {
    for (uint32_t rows : row_counts) {
      for (uint32_t cols : col_counts) {
        INFO(set->name << " " << rows << " x " << cols);
        const auto w = random_values(size_t{rows} * cols, rows * 1000 + cols);
        const auto b = random_values(rows, rows + 7 * cols);
        const auto x = random_values(cols, cols);
        std::vector<double> expected, scale;
        reference_product(w, b, rows, cols, x, &expected, &scale);

        std::vector<float> y(rows, std::numeric_limits<float>::quiet_NaN());
        set->matrix_vector(w.data(), b.data(), rows, cols, x.data(), y.data());

        flipnet::PackedLayer packed;
        flipnet::Arena measure = flipnet::Arena::measuring();
        packed.init(rows, cols, flipnet::blob::Activation::kIdentity, *set, measure);
        std::vector<uint8_t> memory(measure.used() + 64);
        flipnet::Arena arena(flipnet::MutableByteSpan(memory.data(), memory.size()));
        packed.init(rows, cols, flipnet::blob::Activation::kIdentity, *set, arena);
        REQUIRE(!arena.overflowed());
        for (uint32_t r = 0; r < rows; ++r) packed.set_row(r, w.data() + size_t{r} * cols, b[r]);
        std::vector<float> padded_x(cols, 0.0f);
        for (uint32_t c = 0; c < cols; ++c) padded_x[c] = x[c];
        std::vector<float> packed_y(packed.padded_rows(), std::numeric_limits<float>::quiet_NaN());
        packed.forward(padded_x.data(), packed_y.data());

        for (uint32_t r = 0; r < rows; ++r) {
          const double tolerance = 1e-6 * scale[r] + 1e-7;
          CHECK(std::fabs(y[r] - expected[r]) <= tolerance);
          CHECK(std::fabs(packed_y[r] - expected[r]) <= tolerance);
        }
        for (uint32_t r = rows; r < packed.padded_rows(); ++r) CHECK(packed_y[r] == 0.0f);
      }
    }
  }
}

TEST_CASE("the vectorized GELU is within 2e-7 of the erf form, at every lane position",
          "[kernels]") {
  std::vector<float> xs;
  for (int i = -120000; i <= 120000; ++i) xs.push_back(static_cast<float>(i) * 1e-4f);
  for (float x : {0.0f, -0.0f, 1.0f, -1.0f, 4.0f * 1.41421356f, 30.0f, -30.0f, 1e-30f, -1e-30f})
    xs.push_back(x);
  for (const KernelSet* set : kernel_sets()) {
    INFO(set->name);
    // An odd count so the partial tail runs too.
    std::vector<float> values = xs;
    set->gelu(values.data(), static_cast<uint32_t>(values.size()));
    double worst = 0.0;
    for (size_t i = 0; i < xs.size(); ++i) {
      const double error =
          std::fabs(values[i] - gelu(xs[i])) / std::max(1.0, std::fabs(double{xs[i]}));
      worst = std::max(worst, error);
    }
    CHECK(worst <= 2e-7);
    float special[3] = {std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::infinity(), -1.5f};
    set->gelu(special, 3);
    CHECK(std::isnan(special[0]));
    CHECK(special[1] == std::numeric_limits<float>::infinity());
    CHECK(std::fabs(special[2] - gelu(-1.5)) <= 2e-7);
  }
}

TEST_CASE("the split complex multiply-add matches double", "[kernels]") {
  for (const KernelSet* set : kernel_sets()) {
    for (uint32_t count : {1u, 3u, 4u, 9u, 16u, 17u, 175u}) {
      INFO(set->name << " " << count);
      const auto a = random_values(2 * count, count);
      const auto g = random_values(2 * count, count + 1);
      auto sum = random_values(2 * count, count + 2);
      const auto before = sum;
      set->complex_multiply_add(a.data(), a.data() + count, g.data(), g.data() + count, count,
                                sum.data(), sum.data() + count);
      for (uint32_t i = 0; i < count; ++i) {
        const double re = before[i] + double{a[i]} * g[i] - double{a[count + i]} * g[count + i];
        const double im =
            before[count + i] + double{a[i]} * g[count + i] + double{a[count + i]} * g[i];
        CHECK(std::fabs(sum[i] - re) <= 1e-6);
        CHECK(std::fabs(sum[count + i] - im) <= 1e-6);
      }
    }
  }
}

TEST_CASE("a layer with the inverse FFT folded in equals the layer after the inverse FFT",
          "[kernels]") {
  for (uint32_t n : {1u, 2u, 3u, 4u, 7u, 10u, 17u, 64u, 348u}) {
    INFO("n " << n);
    const uint32_t bins = n / 2 + 1;
    const uint32_t rows = 5;
    const auto w = random_values(size_t{rows} * n, n);
    // A spectrum whose edge imaginary parts are garbage: the inverse ignores them, so must the
    // fold.
    auto split = random_values(2 * bins, n + 1);
    std::vector<flipnet::ComplexFloat> spectrum(bins);
    for (uint32_t k = 0; k < bins; ++k) spectrum[k] = {split[k], split[bins + k]};

    // The plan must start on the arena alignment, which malloc does not give on every target
    // (8 bytes on 32-bit Arm): align inside a little slack.
    const size_t plan_bytes = flipnet::RealFft::required_bytes(n);
    std::vector<uint8_t> plan(plan_bytes + flipnet::Arena::kAlignment);
    void* plan_start = plan.data();
    size_t plan_space = plan.size();
    REQUIRE(std::align(flipnet::Arena::kAlignment, plan_bytes, plan_start, plan_space) != nullptr);
    flipnet::RealFft fft;
    REQUIRE(
        fft.init(n, flipnet::MutableByteSpan(static_cast<uint8_t*>(plan_start), plan_bytes)).ok());
    std::vector<float> row(n);
    fft.inverse(spectrum.data(), row.data());

    std::vector<double> cosines(n), sines(n);
    flipnet::fill_unit_circle(n, cosines.data(), sines.data());
    std::vector<float> folded(2 * bins);
    for (uint32_t r = 0; r < rows; ++r) {
      flipnet::fold_inverse_fft_row(w.data() + size_t{r} * n, n, cosines.data(), sines.data(),
                                    folded.data());
      CHECK(folded[bins] == 0.0f);
      if (n % 2 == 0) CHECK(folded[bins + n / 2] == 0.0f);
      double through_fft = 0.0, through_fold = 0.0, scale = 0.0;
      for (uint32_t j = 0; j < n; ++j) {
        through_fft += double{w[size_t{r} * n + j]} * row[j];
        scale += std::fabs(double{w[size_t{r} * n + j]} * row[j]);
      }
      for (uint32_t i = 0; i < 2 * bins; ++i) through_fold += double{folded[i]} * split[i];
      CHECK(std::fabs(through_fold - through_fft) <= 1e-5 * (scale + 1.0));
    }
  }
}
