# Cross build for 32-bit ARM Linux, hard-float ABI (Debian armhf: ARMv7-A, Thumb-2, VFPv3-D16,
# float arguments in VFP registers), e.g. Raspberry Pi 2+ and most older boards.
#
#   cmake -S . -B build-armhf -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-linux-gnueabihf.cmake \
#         -DSHIZUKU_WITH_GLES=OFF
#   cmake --build build-armhf -j"$(nproc)" && ctest --test-dir build-armhf
#
# Needs Debian's g++-arm-linux-gnueabihf and binutils-arm-linux-gnueabihf (compiler, nm, ar,
# the target's libc/libstdc++ under /usr/arm-linux-gnueabihf) and qemu-user (qemu-arm), which
# runs the target's tests: gtest_discover_tests and ctest go through CMAKE_CROSSCOMPILING_EMULATOR.
# `.ci/install-deps --cross` installs them all.
#
# No -march/-mfpu/-mfloat-abi flags are added: Debian's armhf compiler defaults to
# -march=armv7-a+fp -mfpu=vfpv3-d16 -mthumb -mfloat-abi=hard, which is the armhf ABI that
# the target's libraries are built for. tests/checks.cmake fails the configure if the
# compiler does not use the hard-float calling convention (__ARM_PCS_VFP).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)    # GoogleTest's project() also enables C
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
# nm, ar, ranlib, objdump... are found from the compiler's prefix (arm-linux-gnueabihf-nm, ...).

# Libraries, headers and CMake packages come from the target's root only; programs (build
# tools) from the host.
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# binfmt_misc is not relied on: the target's programs are run by qemu explicitly, with the
# target's dynamic loader and libraries taken from /usr/arm-linux-gnueabihf.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-arm;-L;/usr/arm-linux-gnueabihf")
