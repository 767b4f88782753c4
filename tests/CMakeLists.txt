# GoogleTest is built from Debian's source package (/usr/src/googletest, package
# `googletest`) so that native, sanitizer and cross builds all get a matching library.
set(SHIZUKU_GTEST_SOURCE_DIR /usr/src/googletest CACHE PATH "GoogleTest sources")
if(NOT EXISTS ${SHIZUKU_GTEST_SOURCE_DIR}/CMakeLists.txt)
  message(FATAL_ERROR "GoogleTest sources not found at ${SHIZUKU_GTEST_SOURCE_DIR} "
                      "(apt-get install googletest)")
endif()
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
add_subdirectory(${SHIZUKU_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
# GoogleTest's own code is not held to the project's warning set.
foreach(t gtest gtest_main)
  target_compile_options(${t} PRIVATE -w)
  get_target_property(_inc ${t} INTERFACE_INCLUDE_DIRECTORIES)
  set_target_properties(${t} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_inc}")
endforeach()
include(GoogleTest)

# Every tests/test_*.cpp goes into one executable.
file(GLOB SHIZUKU_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(shizuku_tests ${SHIZUKU_TEST_SOURCES})
target_link_libraries(shizuku_tests PRIVATE shizuku_core gtest_main)
target_compile_definitions(shizuku_tests PRIVATE
  SHIZUKU_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHIZUKU_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(shizuku_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# The no-heap test: its own program, because it replaces the global allocation functions and
# wraps malloc & co. at link time for everything linked into it (the core included).
add_executable(shizuku_noalloc_tests noalloc_main.cpp)
target_link_libraries(shizuku_noalloc_tests PRIVATE shizuku_core gtest_main)
target_link_options(shizuku_noalloc_tests PRIVATE
  -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign)
gtest_discover_tests(shizuku_noalloc_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# The programs' options, exit statuses and reports.
include(${CMAKE_CURRENT_SOURCE_DIR}/programs.cmake)

# Checks that are not GoogleTest cases (object-code symbol check of the core, etc.).
include(${CMAKE_CURRENT_SOURCE_DIR}/checks.cmake OPTIONAL)
