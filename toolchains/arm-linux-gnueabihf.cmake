# 32-bit Arm Linux ECUs, hard-float ABI: cmake --preset armhf (docs/targets.md). Debian's armhf
# baseline is ARMv7-A with VFPv3-D16, so the vector kernels lower to scalar VFP code (GCC keeps
# float vectors off NEON even with -mfpu=neon, since ARMv7 NEON flushes denormals to zero).
set(FLIPNET_TARGET_TRIPLE arm-linux-gnueabihf)
set(FLIPNET_TARGET_PROCESSOR armv7l)
set(FLIPNET_TARGET_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
