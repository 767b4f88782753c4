cmake_minimum_required(VERSION 3.25)
project(shizuku VERSION 0.1.0 LANGUAGES CXX)

# ---- Options -----------------------------------------------------------------------------
option(SHIZUKU_WITH_GLES "Build what needs EGL/GLES 2.0 (render_gles, shizuku-demo)" ON)
option(SHIZUKU_SANITIZE "Build everything with AddressSanitizer + UBSan" OFF)
option(SHIZUKU_FIXED_TRAP "Trap on any overflow of a plain (non-saturating) Fixed operation" OFF)
option(SHIZUKU_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHIZUKU_FUZZ "libFuzzer targets (tests/fuzz/; clang): ASan + UBSan + fuzzer-no-link everywhere" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors on GCC and Clang, everywhere in the project.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
# The same floating-point results on every target: no fused multiply-add contraction, and
# sqrt() is the instruction, not a libm call that sets errno.
add_compile_options(-ffp-contract=off -fno-math-errno)

if(SHIZUKU_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(SHIZUKU_FIXED_TRAP ON CACHE BOOL "" FORCE)
endif()
if(SHIZUKU_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHIZUKU_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  # Everything is instrumented for coverage and checked; only the fuzz targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  set(SHIZUKU_FIXED_TRAP ON CACHE BOOL "" FORCE)
endif()

add_subdirectory(core)
add_subdirectory(platform)
if(SHIZUKU_WITH_GLES)
  add_subdirectory(render_gles)
endif()
if(SHIZUKU_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHIZUKU_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
