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
add_executable(shizuku_tests ${SHIZUKU_TEST_SOURCES}
  ${PROJECT_SOURCE_DIR}/platform/bench/wave_experiments.cpp
  ${PROJECT_SOURCE_DIR}/platform/demo/demo_hud.cpp)  # the heads-up text (no GL)
target_include_directories(shizuku_tests PRIVATE ${PROJECT_SOURCE_DIR})
# SHIZUKU_UNITY (CI's sanitizer and cross builds): the test files compiled eight to a unit,
# about a third less compile time. Each file keeps its helpers in a namespace of its own name,
# so that they cannot meet; the render tests (X11's macros) stay on their own.
option(SHIZUKU_UNITY "Compile the test files several to a unit (faster, for CI)" OFF)
if(SHIZUKU_UNITY)
  set_target_properties(shizuku_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  file(GLOB _render_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_render*.cpp)
  set_source_files_properties(${_render_tests} PROPERTIES SKIP_UNITY_BUILD_INCLUDE ON)
endif()
target_link_libraries(shizuku_tests PRIVATE shizuku_core gtest_main)
# The long runs (lab on loop, ledger checked every step): an hour of simulated time natively;
# 10 minutes where every test runs 5-20x slower (under qemu, under the sanitizers), where an
# hour of the same loop finds nothing ten minutes do not, and CI must finish in 30 minutes.
if(CMAKE_CROSSCOMPILING OR SHIZUKU_SANITIZE)
  set(SHIZUKU_LONG_RUN_SECONDS 600 CACHE STRING "simulated seconds of the long-run tests")
else()
  set(SHIZUKU_LONG_RUN_SECONDS 3600 CACHE STRING "simulated seconds of the long-run tests")
endif()
math(EXPR SHIZUKU_LONG_RUN_LOOPS "${SHIZUKU_LONG_RUN_SECONDS} / 12")  # lab's duration: 12 s
target_compile_definitions(shizuku_tests PRIVATE
  SHIZUKU_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHIZUKU_BINARY_DIR="${CMAKE_BINARY_DIR}"
  SHIZUKU_LONG_RUN_SECONDS=${SHIZUKU_LONG_RUN_SECONDS})
# One CTest test per GoogleTest case, or (SHIZUKU_TEST_SHARDS = N > 0) the cases in N
# processes, GoogleTest's own sharding: where a process takes long to start (0.6 s under
# ASan, 0.4 s under qemu-user, against 0.03 s natively) 680 starts are most of the suite's
# time. The GL cases (Render*) are one test of their own, named so that CI can run it
# without leak detection (.ci/run, SHIZUKU_GL_TESTS).
set(SHIZUKU_TEST_SHARDS 0 CACHE STRING "0: a CTest test per GoogleTest case; N: N shard processes")
if(SHIZUKU_TEST_SHARDS GREATER 0)
  math(EXPR _last "${SHIZUKU_TEST_SHARDS} - 1")
  foreach(i RANGE ${_last})
    add_test(NAME gtest_shard_${i} COMMAND shizuku_tests --gtest_filter=-Render*)
    set_tests_properties(gtest_shard_${i} PROPERTIES TIMEOUT 1500 COST 1000
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${SHIZUKU_TEST_SHARDS};GTEST_SHARD_INDEX=${i}")
  endforeach()
  add_test(NAME Render_gtest_cases COMMAND shizuku_tests --gtest_filter=Render*)
  set_tests_properties(Render_gtest_cases PROPERTIES TIMEOUT 1500)
else()
  gtest_discover_tests(shizuku_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endif()

# The no-heap test: its own program, because it replaces the global allocation functions and
# wraps malloc & co. at link time for everything linked into it (the core included).
add_executable(shizuku_noalloc_tests noalloc_main.cpp)
target_link_libraries(shizuku_noalloc_tests PRIVATE shizuku_core gtest_main)
target_link_options(shizuku_noalloc_tests PRIVATE
  -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign)
if(SHIZUKU_TEST_SHARDS GREATER 0)
  add_test(NAME noalloc_gtest_cases COMMAND shizuku_noalloc_tests)
  set_tests_properties(noalloc_gtest_cases PROPERTIES TIMEOUT 1500)
else()
  gtest_discover_tests(shizuku_noalloc_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endif()

# The programs' options, exit statuses and reports.
include(${CMAKE_CURRENT_SOURCE_DIR}/programs.cmake)

# PNG files checked by a second decoder: a test case writes them (Png_WriteRgb) with the
# pixels they must hold, then tests/png_check.py (Python's struct, zlib and crc32) decodes them.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_png_dir ${CMAKE_CURRENT_BINARY_DIR}/png-check)
  file(MAKE_DIRECTORY ${_png_dir})
  add_test(NAME png_files_written COMMAND shizuku_tests
    --gtest_filter=Png.WritesTheFilesThePythonDecoderChecks)
  set_tests_properties(png_files_written PROPERTIES FIXTURES_SETUP png_files
    ENVIRONMENT "SHIZUKU_PNG_CHECK_DIR=${_png_dir}")
  add_test(NAME png_files_decoded_by_python
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/png_check.py ${_png_dir})
  set_tests_properties(png_files_decoded_by_python PROPERTIES FIXTURES_REQUIRED png_files)
else()
  message(STATUS "shizuku: no python3: the PNG files are not checked by a second decoder")
endif()

# Checks that are not GoogleTest cases (object-code symbol check of the core, etc.).
include(${CMAKE_CURRENT_SOURCE_DIR}/checks.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/web.cmake OPTIONAL)

# ---- Issue 5: renderer, platform and input tests -------------------------------------------
# test_input.cpp (touch, tracker, input logs, PNG) needs no GL and runs in every build;
# test_render.cpp renders headless with EGL and is compiled in only with SHIZUKU_WITH_GLES.
target_link_libraries(shizuku_tests PRIVATE shizuku_input shizuku_common)
if(SHIZUKU_WITH_GLES)
  target_link_libraries(shizuku_tests PRIVATE shizuku_app shizuku_display shizuku_render)
  # The fragment counter of shizuku-render-bench (test_render_glass.cpp checks it).
  target_sources(shizuku_tests PRIVATE ${PROJECT_SOURCE_DIR}/platform/bench/render_count.cpp)
  target_compile_definitions(shizuku_tests PRIVATE SHIZUKU_TEST_RENDER=1
    SHIZUKU_DEMO_PATH="$<TARGET_FILE:shizuku-demo>")
  add_dependencies(shizuku_tests shizuku-demo)
  # The window test drives shizuku-demo with XTest events under Xvfb.
  find_path(SHIZUKU_XTEST_INCLUDE X11/extensions/XTest.h)
  find_library(SHIZUKU_XTEST_LIB Xtst)
  if(SHIZUKU_XTEST_INCLUDE AND SHIZUKU_XTEST_LIB AND SHIZUKU_X11_LIB)
    target_compile_definitions(shizuku_tests PRIVATE SHIZUKU_TEST_XTEST=1)
    target_link_libraries(shizuku_tests PRIVATE ${SHIZUKU_XTEST_LIB} ${SHIZUKU_X11_LIB})
  endif()
  find_program(SHIZUKU_XVFB_RUN xvfb-run)
  if(SHIZUKU_XVFB_RUN AND SHIZUKU_XTEST_LIB)
    add_test(NAME RenderWindow.UnderXvfb
      COMMAND ${SHIZUKU_XVFB_RUN} -a -s "-screen 0 800x600x24"
              $<TARGET_FILE:shizuku_tests> --gtest_filter=RenderWindow.*)
    set_tests_properties(RenderWindow.UnderXvfb PROPERTIES TIMEOUT 300 LABELS render
      ENVIRONMENT "SHIZUKU_WINDOW_TEST=1")
  endif()
  # shizuku-demo's outside: headless frames, bad options, the DRM backend without /dev/dri.
  set(_demo_out ${CMAKE_BINARY_DIR}/test-frames)
  shizuku_program_test(demo_headless_frames PROGRAM shizuku-demo
    ARGS tap-cup --headless --frames 4 --size 160x120 --out ${_demo_out}
    STDOUT "frames 4 .*state_hash [0-9a-f]+.*frame_0003.png.*contact.png")
  shizuku_program_test(demo_bench PROGRAM shizuku-demo ARGS tap-cup --bench --seconds 1
    --size 160x120 STDOUT "frames 61 .*fps [0-9.]+")
  shizuku_program_test(demo_conventional_model PROGRAM shizuku-demo
    ARGS tap-cup --bench --seconds 2 --size 64x48 --model conventional
    STDOUT "conventional model.*volume error 0 uL")
  shizuku_program_test(demo_compare_models PROGRAM shizuku-demo
    ARGS lab --compare-models 40 --seconds 2 --size 160x120
    STDOUT "key, no splashes .*key, splashes .*conventional .*conventional / key, no splashes +full frame [0-9.]+x \\(median\\) [0-9.]+x \\(mean\\); falling liquid [0-9.]+x")
  # Input logs: a replay applies each record at its step; bad logs are one-line errors.
  set(_logs ${CMAKE_CURRENT_SOURCE_DIR}/data)
  shizuku_program_test(demo_replays_an_input_log PROGRAM shizuku-demo
    ARGS ${_logs}/cup-tap.scene --input ${_logs}/cup-tap.log --bench --size 64x48
    STDOUT "180 steps.*container cup: 50.0 mL at 5.50 6.00 0.00.*volume error 0 uL.*state_hash 41253f8e0aed5209")
  shizuku_program_test(demo_input_log_out_of_order PROGRAM shizuku-demo
    ARGS ${_logs}/cup-tap.scene --input ${_logs}/out-of-order.log --bench RC 2
    STDERR "out-of-order.log:3: step 5 comes after step 10" STDERR_LINES 1)
  shizuku_program_test(demo_input_log_record_after_end PROGRAM shizuku-demo
    ARGS ${_logs}/cup-tap.scene --input ${_logs}/after-end.log --bench RC 2
    STDERR "after-end.log:5: a record after the log's end \\(line 4\\)" STDERR_LINES 1)
  shizuku_program_test(demo_input_log_no_such_tap_or_container PROGRAM shizuku-demo
    ARGS ${_logs}/cup-tap.scene --input ${_logs}/no-such-tap.log --bench --size 64x48
    STDOUT "input: 1 pose and 2 tap commands skipped"
    STDERR "tap 99 cannot be opened.*container 99 cannot be moved" STDERR_LINES 2)
  shizuku_program_test(demo_input_log_not_a_log PROGRAM shizuku-demo
    ARGS ${_logs}/cup-tap.scene --input ${_logs}/cup-tap.scene --bench RC 2
    STDERR "not a shizuku input log" STDERR_LINES 1)
  shizuku_program_test(demo_input_log_of_another_scene PROGRAM shizuku-demo
    ARGS tap-cup --input ${_logs}/cup-tap.log --bench --size 64x48
    STDERR "recorded on scene 'cup-tap', replaying on 'tap-cup'.*container 0 cannot be moved"
    STDERR_LINES 2)
  # On a copy: if the check ever failed, the source data would not be truncated.
  configure_file(${_logs}/cup-tap.log ${CMAKE_CURRENT_BINARY_DIR}/logs/cup-tap.log COPYONLY)
  set(_copy ${CMAKE_CURRENT_BINARY_DIR}/logs)
  shizuku_program_test(demo_record_onto_the_input PROGRAM shizuku-demo
    ARGS ${_logs}/cup-tap.scene --input ${_copy}/cup-tap.log --record ${_copy}/../logs/cup-tap.log
    RC 2 STDERR "same file" STDERR_LINES 1)
  shizuku_program_test(demo_touch_headless PROGRAM shizuku-demo ARGS --headless --touch /dev/null
    RC 2 STDERR "need a live run" STDERR_LINES 1)
  shizuku_program_test(demo_layers PROGRAM shizuku-demo
    ARGS tap-cup --bench --seconds 1 --size 64x48 --layers table,falling STDOUT "frames 61 ")
  shizuku_program_test(demo_bad_layers PROGRAM shizuku-demo ARGS --layers table,,glas RC 2
    STDERR "--layers" STDERR_LINES 1)
  shizuku_program_test(demo_unknown_option PROGRAM shizuku-demo ARGS --frobnicate RC 2
    STDERR "frobnicate" STDERR_LINES 1)
  shizuku_program_test(demo_bad_size PROGRAM shizuku-demo ARGS --size 12 RC 2
    STDERR "--size" STDERR_LINES 1)
  shizuku_program_test(demo_out_not_a_directory PROGRAM shizuku-demo
    ARGS tap-cup --headless --frames 1 --size 64x48 --out /dev/null RC 2
    STDERR "--out: /dev/null: not a directory" STDERR_LINES 1)
  shizuku_program_test(demo_hex_seconds PROGRAM shizuku-demo ARGS tap-cup --bench --seconds 0x10
    RC 2 STDERR "--seconds: '0x10' is not a number" STDERR_LINES 1)
  shizuku_program_test(demo_compare_models_too_many PROGRAM shizuku-demo
    ARGS lab --compare-models 150 --size 64x48 RC 2
    STDERR "--compare-models: '150' is more than scene 'lab' takes \\(at most [0-9]+" STDERR_LINES 1)
  shizuku_program_test(demo_no_such_scene PROGRAM shizuku-demo ARGS no-such-scene RC 2
    STDERR "no-such-scene" STDERR_LINES 1)
  shizuku_program_test(demo_drm_without_device PROGRAM shizuku-demo ARGS --platform drm RC 1
    STDERR "drm: " STDERR_LINES 1)
endif()
# ---- end of issue 5 ---------------------------------------------------------------------------
