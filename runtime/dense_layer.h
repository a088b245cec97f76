// One fully connected layer, weights used in place from the blob: pre = W x + b, post = act(pre).
#pragma once

#include <cstdint>

#include "runtime/blob_format.h"
#include "runtime/kernels/kernel_set.h"

namespace flipnet {

struct DenseLayer {
  const float* weight = nullptr;  // outputs x inputs, row-major (PyTorch's Linear.weight)
  const float* bias = nullptr;    // outputs
  uint32_t inputs = 0;
  uint32_t outputs = 0;
  blob::Activation activation = blob::Activation::kIdentity;
  // The loops to run it with, set by prepare_model (the fastest this CPU has); null means the
  // portable set.
  const kernels::KernelSet* kernels = nullptr;

  const kernels::KernelSet& kernel_set() const {
    return kernels != nullptr ? *kernels : kernels::portable_kernels();
  }

  // pre = W in + b. `in` and `pre` must not overlap.
  void affine(const float* in, float* pre) const;
  // out = act(W in + b); `in` and `out` must not overlap.
  void forward(const float* in, float* out) const;
  // row = row * W: the vector-Jacobian product through the affine part (row has outputs values,
  // result inputs values). `row` and `result` must not overlap.
  void transpose_multiply(const float* row, float* result) const;
};

}  // namespace flipnet
