# Shared part of the Debian cross toolchain files: the caller sets FLIPNET_TARGET_TRIPLE,
# FLIPNET_TARGET_PROCESSOR and FLIPNET_TARGET_QEMU, then includes this file (docs/targets.md).
#
# Debian's cross compilers (g++-<triple>) link against the C library in /usr/<triple>; every other
# target library (KISS FFT, and libzip/OpenSSL for the tests) comes from multiarch packages
# (libkissfft-dev:arm64 ...) in /usr/lib/<triple>. Header-only packages (Eigen, Catch2, CLI11,
# nlohmann-json) are architecture-independent and are found where the host's are.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${FLIPNET_TARGET_PROCESSOR})
set(CMAKE_LIBRARY_ARCHITECTURE ${FLIPNET_TARGET_TRIPLE})

set(CMAKE_C_COMPILER ${FLIPNET_TARGET_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FLIPNET_TARGET_TRIPLE}-g++)
set(CMAKE_AR ${FLIPNET_TARGET_TRIPLE}-ar CACHE FILEPATH "")
set(CMAKE_RANLIB ${FLIPNET_TARGET_TRIPLE}-ranlib CACHE FILEPATH "")
set(CMAKE_STRIP ${FLIPNET_TARGET_TRIPLE}-strip CACHE FILEPATH "")
set(CMAKE_SIZE ${FLIPNET_TARGET_TRIPLE}-size CACHE FILEPATH "binutils size of the target, for the size report")

# Programs run on the build machine; libraries, headers and packages are searched for the target
# only (lib/<triple> under /usr, and the toolchain's own /usr/<triple>), never in the host's
# x86-64 directories.
set(CMAKE_FIND_ROOT_PATH /usr/${FLIPNET_TARGET_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# pkg-config (FindOpenSSL asks it) must read the target's .pc files, not the host's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${FLIPNET_TARGET_TRIPLE}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

# Test binaries run under qemu-user (Debian qemu-user) with the C and C++ libraries they were
# linked against: -L makes the toolchain's sysroot the guest's /, and LD_LIBRARY_PATH puts its
# lib/ before the multiarch libc6:<arch> that the host's ld.so.cache also lists. A loader from
# one glibc build with the libc of another hangs the first pthread_create (seen with qemu 7.2:
# 2.36-8cross1 against 2.36-9+deb12u15). KISS FFT still comes from /usr/lib/<triple>.
find_program(FLIPNET_QEMU ${FLIPNET_TARGET_QEMU})
if(FLIPNET_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${FLIPNET_QEMU} -L /usr/${FLIPNET_TARGET_TRIPLE}
      -E LD_LIBRARY_PATH=/usr/${FLIPNET_TARGET_TRIPLE}/lib)
endif()
