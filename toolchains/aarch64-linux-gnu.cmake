# 64-bit Arm Linux ECUs (ARMv8-A, NEON always there): cmake --preset aarch64 (docs/targets.md).
set(FLIPNET_TARGET_TRIPLE aarch64-linux-gnu)
set(FLIPNET_TARGET_PROCESSOR aarch64)
set(FLIPNET_TARGET_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
