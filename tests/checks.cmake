# Checks that are not GoogleTest cases. Included from tests/CMakeLists.txt.

# core_symbols: the core's object code references no symbol outside a small allowlist
# (compiler-runtime helpers, memcpy & co., stack protector): no malloc/free, no operator
# new/delete, no __cxa_* (exceptions, guards, atexit), no typeinfo, no libm, no stdio.
# See tests/core_symbols.cmake. CMAKE_NM is the target's nm, so this also runs in the
# cross builds (it runs nm on the host, not the target's code under the emulator).
if(TARGET shizuku_core)
  if(NOT CMAKE_NM)
    message(FATAL_ERROR "checks.cmake: CMAKE_NM is not set; core_symbols needs nm (binutils)")
  endif()
  add_test(NAME core_symbols
    COMMAND ${CMAKE_COMMAND}
      -DNM=${CMAKE_NM}
      -DLIB=$<TARGET_FILE:shizuku_core>
      -DSANITIZE=${SHIZUKU_SANITIZE}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/core_symbols.cmake)
  set_tests_properties(core_symbols PROPERTIES LABELS static TIMEOUT 120)
endif()

# 32-bit ARM: the project is built for the hard-float ABI (armhf) only; Debian's
# arm-linux-gnueabihf compiler does so by default (toolchains/arm-linux-gnueabihf.cmake).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(arm|ARM)" AND NOT CMAKE_SYSTEM_PROCESSOR MATCHES "64")
  include(CheckCXXSourceCompiles)
  check_cxx_source_compiles([=[
    #if !defined(__ARM_PCS_VFP)
    #error "not the hard-float calling convention"
    #endif
    int main() { return 0; }
  ]=] SHIZUKU_ARM_HARD_FLOAT)
  if(NOT SHIZUKU_ARM_HARD_FLOAT)
    message(FATAL_ERROR "32-bit ARM target without the hard-float ABI (__ARM_PCS_VFP): use "
                        "arm-linux-gnueabihf (toolchains/arm-linux-gnueabihf.cmake)")
  endif()
endif()

# core_transfers_only: every change of a volume in the core goes through the one Transfer
# primitive (tests/transfers_only.cmake says how it is checked).
add_test(NAME core_transfers_only
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/core/src
    -P ${CMAKE_CURRENT_SOURCE_DIR}/transfers_only.cmake)
set_tests_properties(core_transfers_only PROPERTIES LABELS static TIMEOUT 60)

# room_sizes: core files, program mains and World::Step() stay small (tests/room_sizes.cmake).
add_test(NAME room_sizes
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/room_sizes.cmake)
set_tests_properties(room_sizes PROPERTIES LABELS static TIMEOUT 60)

# test_namespaces: each test file's helpers in a namespace of its own name (the unity build).
add_test(NAME test_namespaces
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/test_namespaces.cmake)
set_tests_properties(test_namespaces PROPERTIES LABELS static TIMEOUT 60)
