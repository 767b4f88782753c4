# Programs' main functions and the platform backends.
# shizuku-sim links the core only (no GL, no platform backend).
add_executable(shizuku-sim sim_main.cpp report_json.cpp scene_load.cpp)
target_link_libraries(shizuku-sim PRIVATE shizuku_core)

# shizuku-bench: side-by-side measurements; `shizuku-bench math` is the accuracy sweep and
# cost of the scalar math (docs/accuracy.md). Subcommands are rows of bench_main.cpp's table.
add_executable(shizuku-bench bench_main.cpp bench_math.cpp bench_common.cpp bench_models.cpp
  bench_scalars.cpp bench_knobs.cpp bench_svg.cpp)
target_link_libraries(shizuku-bench PRIVATE shizuku_core)

# ---- Issue 5: input, platform backends and shizuku-demo -------------------------------------
# Input without GL (evdev touch, Polhemus tracker, input logs, input -> pose) and the PNG
# writer: used by shizuku-demo and the tests, built in every configuration (cross builds too).
add_library(shizuku_platform STATIC
  input_log.cpp input_control.cpp input_touch.cpp input_tracker.cpp png_write.cpp)
target_include_directories(shizuku_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shizuku_platform PUBLIC shizuku_core)

if(SHIZUKU_WITH_GLES)
  # The EGL backends (platform.h): surfaceless always; X11 and DRM/KMS when their libraries
  # are there (.ci/install-deps installs them), else they say at run time that they were not
  # built.
  find_path(SHIZUKU_X11_INCLUDE X11/Xlib.h)
  find_library(SHIZUKU_X11_LIB X11)
  find_path(SHIZUKU_DRM_INCLUDE xf86drm.h)
  find_path(SHIZUKU_DRM_KERNEL_INCLUDE drm.h PATH_SUFFIXES libdrm)
  find_library(SHIZUKU_DRM_LIB drm)
  find_path(SHIZUKU_GBM_INCLUDE gbm.h)
  find_library(SHIZUKU_GBM_LIB gbm)
  add_library(shizuku_platform_gles STATIC
    platform_common.cpp platform_surfaceless.cpp platform_x11.cpp platform_drm.cpp)
  target_include_directories(shizuku_platform_gles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shizuku_platform_gles PUBLIC shizuku_render)
  if(SHIZUKU_X11_INCLUDE AND SHIZUKU_X11_LIB)
    target_compile_definitions(shizuku_platform_gles PRIVATE SHIZUKU_HAVE_X11=1)
    target_include_directories(shizuku_platform_gles PRIVATE ${SHIZUKU_X11_INCLUDE})
    target_link_libraries(shizuku_platform_gles PUBLIC ${SHIZUKU_X11_LIB})
  else()
    message(STATUS "shizuku: no Xlib (libx11-dev): shizuku-demo has no X11 window")
  endif()
  if(SHIZUKU_DRM_INCLUDE AND SHIZUKU_DRM_KERNEL_INCLUDE AND SHIZUKU_DRM_LIB AND
     SHIZUKU_GBM_INCLUDE AND SHIZUKU_GBM_LIB)
    target_compile_definitions(shizuku_platform_gles PRIVATE SHIZUKU_HAVE_DRM=1)
    target_include_directories(shizuku_platform_gles PRIVATE
      ${SHIZUKU_DRM_INCLUDE} ${SHIZUKU_DRM_KERNEL_INCLUDE} ${SHIZUKU_GBM_INCLUDE})
    target_link_libraries(shizuku_platform_gles PUBLIC ${SHIZUKU_GBM_LIB} ${SHIZUKU_DRM_LIB})
  else()
    message(STATUS "shizuku: no libdrm/libgbm (libdrm-dev libgbm-dev): no DRM/KMS backend")
  endif()

  add_executable(shizuku-demo demo_main.cpp scene_load.cpp)
  target_link_libraries(shizuku-demo PRIVATE shizuku_platform_gles shizuku_platform shizuku_render
    shizuku_core)
endif()
# ---- end of issue 5 ---------------------------------------------------------------------------
