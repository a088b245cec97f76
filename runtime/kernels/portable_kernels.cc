// The kernels for the build's own target flags: SSE2 on a portable x86-64 build, NEON on
// aarch64, whatever the flags give with FLIPNET_NATIVE.
#if defined(__AVX512F__)
#define FLIPNET_KERNEL_LANES 16
#elif defined(__AVX__)
#define FLIPNET_KERNEL_LANES 8
#else
#define FLIPNET_KERNEL_LANES 4
#endif
#define FLIPNET_KERNEL_NAMESPACE portable

#include "runtime/kernels/kernel_set_builder.h"

namespace flipnet::kernels {

const KernelSet& portable_kernels() {
#if defined(FLIPNET_NATIVE_BUILD)
  static constexpr KernelSet kSet = portable::make_kernel_set("native");
#else
  static constexpr KernelSet kSet = portable::make_kernel_set("portable");
#endif
  return kSet;
}

}  // namespace flipnet::kernels
