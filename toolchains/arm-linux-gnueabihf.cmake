# 32-bit Arm Linux ECUs, hard-float ABI: cmake --preset armhf (docs/targets.md). Debian's armhf
# baseline is ARMv7-A with VFPv3-D16 and no NEON, so the vector kernels lower to scalar code;
# FLIPNET_NATIVE=ON with FLIPNET_NATIVE_FLAGS="-mfpu=neon-vfpv4" builds for an ECU that has NEON.
set(FLIPNET_TARGET_TRIPLE arm-linux-gnueabihf)
set(FLIPNET_TARGET_PROCESSOR armv7l)
set(FLIPNET_TARGET_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
