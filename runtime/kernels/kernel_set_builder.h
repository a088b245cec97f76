// Everything one instruction set's kernels file needs: the vector type, every kernel, and the
// KernelSet that points at them. Define FLIPNET_KERNEL_NAMESPACE and FLIPNET_KERNEL_LANES first
// (see simd_vector.h); each kernels file then names and returns its set.
#pragma once

#include "runtime/kernels/simd_vector.h"
// (the order matters: the kernels use the vector type)
#include "runtime/kernels/complex_matrix_kernel.h"
#include "runtime/kernels/gelu_kernel.h"
#include "runtime/kernels/kernel_set.h"
#include "runtime/kernels/matrix_vector_kernel.h"
#include "runtime/kernels/panel_matrix_vector_kernel.h"
#include "runtime/kernels/spectrum_kernel.h"

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

constexpr KernelSet make_kernel_set(const char* name) {
  return KernelSet{name,
                   kLanes,
                   kGroup,
                   &matrix_vector,
                   &panel_matrix_vector,
                   &complex_multiply_add,
                   &complex_matrix_multiply,
                   &gelu};
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE
