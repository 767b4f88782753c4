# Cross build for 64-bit ARM Linux (boards, phones' Linux userland): arm64 / aarch64.
#
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=toolchains/aarch64-linux-gnu.cmake \
#         -DSHIZUKU_WITH_GLES=OFF
#   cmake --build build-aarch64 -j"$(nproc)" && ctest --test-dir build-aarch64
#
# Needs Debian's g++-aarch64-linux-gnu and binutils-aarch64-linux-gnu (compiler, nm, ar,
# the target's libc/libstdc++ under /usr/aarch64-linux-gnu) and qemu-user (qemu-aarch64), which
# runs the target's tests: gtest_discover_tests and ctest go through CMAKE_CROSSCOMPILING_EMULATOR.
# `.ci/install-deps --cross` installs them all.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)    # GoogleTest's project() also enables C
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# nm, ar, ranlib, objdump... are found from the compiler's prefix (aarch64-linux-gnu-nm, ...).

# Libraries, headers and CMake packages come from the target's root only; programs (build
# tools) from the host.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# binfmt_misc is not relied on: the target's programs are run by qemu explicitly, with the
# target's dynamic loader and libraries taken from /usr/aarch64-linux-gnu.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/usr/aarch64-linux-gnu")
