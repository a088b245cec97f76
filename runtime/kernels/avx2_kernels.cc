// The kernels for x86-64 CPUs with AVX2 and FMA, in a portable build: this file alone is compiled
// with -mavx2 -mfma -ffp-contract=fast (runtime/CMakeLists.txt), and kernel_set.cc only hands
// it out after asking the CPU.
#define FLIPNET_KERNEL_LANES 8
#define FLIPNET_KERNEL_NAMESPACE avx2

#include "runtime/kernels/kernel_set_builder.h"

namespace flipnet::kernels {

const KernelSet& avx2_kernels() {
  static constexpr KernelSet kSet = avx2::make_kernel_set("avx2-fma");
  return kSet;
}

}  // namespace flipnet::kernels
