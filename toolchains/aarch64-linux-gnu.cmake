# Cross-compile for 64-bit ARM Linux (Debian bookworm, aarch64-linux-gnu) with
# Debian's g++-aarch64-linux-gnu against an arm64 sysroot, and run what it
# builds under qemu-aarch64-static. tools/build_arm64.sh makes the sysroot and
# uses this file; see docs/ARM.md.
#
#   cmake -S . -B build-arm64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/aarch64-linux-gnu.cmake \
#         [-DCONTOUR_ARM64_SYSROOT=/path/to/sysroot]
#
# A sysroot and not Debian's multiarch (:arm64 packages in /): libgdal32, which
# libopencv-imgcodecs406 needs, is not Multi-Arch: same, so apt would remove the
# amd64 OpenCV to install the arm64 one.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

if(NOT CONTOUR_ARM64_SYSROOT)
  if(DEFINED ENV{CONTOUR_ARM64_SYSROOT})
    set(CONTOUR_ARM64_SYSROOT "$ENV{CONTOUR_ARM64_SYSROOT}")
  else()
    set(CONTOUR_ARM64_SYSROOT /var/cache/contour/sysroot-arm64)
  endif()
endif()
if(NOT EXISTS "${CONTOUR_ARM64_SYSROOT}/usr/include/stdio.h")
  message(FATAL_ERROR "no arm64 sysroot at ${CONTOUR_ARM64_SYSROOT}: run tools/build_arm64.sh (or set CONTOUR_ARM64_SYSROOT)")
endif()
# try_compile projects re-read this file: hand them the sysroot too.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES CONTOUR_ARM64_SYSROOT)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_SYSROOT "${CONTOUR_ARM64_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH "${CONTOUR_ARM64_SYSROOT}")

# char is unsigned on ARM and signed on x86-64: keep the x86-64 meaning so
# that byte-level parsing behaves the same. AArch64 has fused multiply-add and
# GCC contracts a*b+c into it by default in C++; x86-64 without -mfma never
# does, so contraction is off to give the same rounding on both.
set(CMAKE_C_FLAGS_INIT "-fsigned-char -ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT "-fsigned-char -ffp-contract=off")

# Programs (compilers, pkg-config, python) from the build machine; headers,
# libraries and CMake packages from the sysroot only.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config (imgui, libcamera, SDL2) reads the sysroot's arm64 .pc files.
set(ENV{PKG_CONFIG_LIBDIR} "${CONTOUR_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${CONTOUR_ARM64_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${CONTOUR_ARM64_SYSROOT}")

# ctest and gtest_discover_tests run the arm64 programs through qemu, which
# takes the dynamic loader and shared libraries from the sysroot.
find_program(CONTOUR_QEMU_AARCH64 qemu-aarch64-static REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR "${CONTOUR_QEMU_AARCH64}" -L "${CONTOUR_ARM64_SYSROOT}")

# The sysroot carries OpenCV's per-module libraries and headers but not
# libopencv-dev's OpenCVConfig.cmake (cmake/ContourFindOpenCV.cmake).
set(CONTOUR_OPENCV_MANUAL ON CACHE BOOL "Find the OpenCV modules without OpenCVConfig.cmake")
