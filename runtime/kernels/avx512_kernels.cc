// The kernels for x86-64 CPUs with AVX-512F, in a portable build: this file alone is compiled
// with -mavx512f -mfma -ffp-contract=fast (runtime/CMakeLists.txt), and kernel_set.cc only hands
// it out after asking the CPU.
#define FLIPNET_KERNEL_LANES 16
#define FLIPNET_KERNEL_NAMESPACE avx512

#include "runtime/kernels/kernel_set_builder.h"

namespace flipnet::kernels {

const KernelSet& avx512_kernels() {
  static constexpr KernelSet kSet = avx512::make_kernel_set("avx512");
  return kSet;
}

}  // namespace flipnet::kernels
