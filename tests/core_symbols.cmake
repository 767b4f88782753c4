# The static half of "the core makes no heap allocation and calls no library": lists every
# symbol that the object code of the core library references but does not define itself
# (undefined minus defined, over all members of the archive) and fails when one of them is
# not in the allowlist below. Run by the CTest test `core_symbols` (tests/checks.cmake):
#
#   cmake -DNM=<nm> -DLIB=<libshizuku_core.a> [-DSANITIZE=ON] -P tests/core_symbols.cmake
#
# NM is the target's nm (CMAKE_NM: aarch64-linux-gnu-nm in the arm64 cross build, ...),
# GNU nm or llvm-nm. With SANITIZE=ON the sanitizers' runtime entry points are allowed too.
cmake_minimum_required(VERSION 3.25)

if(NOT NM OR NOT LIB)
  message(FATAL_ERROR "usage: cmake -DNM=<nm> -DLIB=<library> [-DSANITIZE=ON] -P ${CMAKE_SCRIPT_MODE_FILE}")
endif()
if(NOT EXISTS "${LIB}")
  message(FATAL_ERROR "core_symbols: ${LIB} does not exist (build the project first)")
endif()

# What the core may reference without defining it. Anchored regular expressions, matched
# against the raw (mangled) names.
set(allowed
  # Compiler-runtime helpers (libgcc / compiler-rt): integer arithmetic the target has no
  # instruction for (64-bit division on armhf, 128-bit on arm64/x86-64), bit counting,
  # the ARM EABI helpers, and the soft floating-point/conversion routines (long double on
  # arm64, float <-> 64-bit integer on armhf...). Pure functions: no allocation, no state.
  "^__aeabi_"
  "^__(u)?(div|mod|divmod)[dt]i[34]$"
  "^__(ashl|ashr|lshr)[dt]i3$"
  "^__mul[dt]i3$"
  "^__mulo[sdt]i4$"
  "^__(clz|ctz|ffs|popcount|parity|bswap)[sdt]i2$"
  "^__u?cmp[dt]i2$"
  "^__neg[dt]i2$"
  "^__(add|sub|mul|div)[hsdtx]f3$"
  "^__neg[hsdtx]f2$"
  "^__(eq|ne|lt|le|gt|ge|unord|cmp)[hsdtx]f2$"
  "^__(extend|trunc)[hsdtxb]f[hsdtxb]f2$"
  "^__fix(uns)?[hsdtx]f[sdt]i$"
  "^__float(un)?[sdt]i[hsdtx]f$"
  "^__powi[sdtx]f2$"
  # What the compiler itself emits for copies, clears and comparisons (bcmp: clang's form
  # of memcmp(...) == 0).
  "^(memcpy|memset|memmove|memcmp|bcmp)$"
  # Stack protector, position-independent code, and the DSO handle.
  "^__stack_chk_(fail|fail_local|guard)$"
  "^_GLOBAL_OFFSET_TABLE_$"
  "^__dso_handle$"
)
# ... but not the ARM EABI's C++ ABI entry points hidden under the same prefix: static
# destructors (__aeabi_atexit = __cxa_atexit), array new/delete helpers (__aeabi_vec_*),
# exception personality routines, TLS.
set(denied
  "^__aeabi_atexit$"
  "^__aeabi_vec_"
  "^__aeabi_unwind_cpp_"
  "^__aeabi_read_tp$"
)
if(SANITIZE)
  # AddressSanitizer / UBSan instrumentation calls into the sanitizer runtime.
  list(APPEND allowed
    "^__(asan|ubsan|sanitizer|lsan)_"
    "^___asan_globals_registered$"
    "^__(start|stop)_asan_globals$"
    "^__odr_asan")
endif()

function(run_nm out_var)
  execute_process(COMMAND "${NM}" ${ARGN} "${LIB}"
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "core_symbols: '${NM} ${ARGN} ${LIB}' failed (${rc}):\n${err}")
  endif()
  # Protect list syntax: demangled names may hold brackets ("operator new[]") and, in
  # principle, semicolons.
  string(REPLACE "[" "<LB>" out "${out}")
  string(REPLACE "]" "<RB>" out "${out}")
  string(REPLACE ";" "<SC>" out "${out}")
  string(REPLACE "\n" ";" out "${out}")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(unprotect out_var text)
  string(REPLACE "<LB>" "[" text "${text}")
  string(REPLACE "<RB>" "]" text "${text}")
  string(REPLACE "<SC>" ";" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# Defined symbols, over all members: "<value> <type> <name>".
run_nm(lines --defined-only --no-sort)
set(defined)
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F]+ [A-Za-z] (.+)$")
    list(APPEND defined "${CMAKE_MATCH_1}")
  endif()
endforeach()
list(REMOVE_DUPLICATES defined)

# Undefined symbols, raw and demangled, in the same (unsorted) order, with the member that
# references them: "<member>:" headers, then "      U <name>" (w/v: weak undefined).
function(undefined_refs names_var members_var)
  run_nm(lines --undefined-only --no-sort ${ARGN})
  set(names)
  set(members)
  set(member "?")
  foreach(line IN LISTS lines)
    if(line MATCHES "^ +[A-Za-z] (.+)$")
      list(APPEND names "${CMAKE_MATCH_1}")
      list(APPEND members "${member}")
    elseif(line MATCHES "^(.+):$")
      set(member "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${names_var} "${names}" PARENT_SCOPE)
  set(${members_var} "${members}" PARENT_SCOPE)
endfunction()
undefined_refs(raw members)
undefined_refs(demangled demangled_members --demangle)
list(LENGTH raw n_raw)
list(LENGTH demangled n_demangled)
if(NOT n_raw EQUAL n_demangled)
  set(demangled "${raw}")    # cannot pair them up: report the raw names
endif()

set(external)      # allowed references, for the summary
set(offenders)     # "name (raw) in member" lines
set(offender_names)
math(EXPR last "${n_raw} - 1")
if(n_raw GREATER 0)
  foreach(i RANGE ${last})
    list(GET raw ${i} name)
    list(FIND defined "${name}" found)
    if(NOT found EQUAL -1)
      continue()    # one member of the core references another: fine
    endif()
    set(ok FALSE)
    foreach(re IN LISTS allowed)
      if(name MATCHES "${re}")
        set(ok TRUE)
        break()
      endif()
    endforeach()
    foreach(re IN LISTS denied)
      if(name MATCHES "${re}")
        set(ok FALSE)
      endif()
    endforeach()
    if(ok)
      list(APPEND external "${name}")
      continue()
    endif()
    list(FIND offender_names "${name}" seen)
    list(GET demangled ${i} pretty)
    list(GET members ${i} member)
    if(seen EQUAL -1)
      list(APPEND offender_names "${name}")
      if(pretty STREQUAL name)
        list(APPEND offenders "  ${name}    (in ${member})")
      else()
        list(APPEND offenders "  ${pretty}    [${name}] (in ${member})")
      endif()
    endif()
  endforeach()
endif()
list(REMOVE_DUPLICATES external)
get_filename_component(libname "${LIB}" NAME)

if(offenders)
  list(LENGTH offender_names n)
  list(JOIN offenders "\n" text)
  unprotect(text "${text}")
  message(FATAL_ERROR
    "core_symbols: ${libname} references ${n} symbol(s) outside the allowlist of "
    "tests/core_symbols.cmake (the core must not allocate, throw, use RTTI or call libc/libm):\n"
    "${text}")
endif()
list(LENGTH external n_ext)
list(JOIN external " " ext_text)
message(STATUS "core_symbols: ${libname} OK: ${n_ext} external reference(s), all allowed: ${ext_text}")
