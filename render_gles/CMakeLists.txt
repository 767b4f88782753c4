# render_gles: the OpenGL ES 2.0 renderer (EGL). It draws what the core produced and
# computes no physics. Its sources arrive with the renderer work (issue 5); until then this
# folder only checks that the EGL and GLES 2.0 headers and libraries are there, so that a
# build with SHIZUKU_WITH_GLES=ON fails early and clearly on a machine without them.
find_path(SHIZUKU_EGL_INCLUDE EGL/egl.h)
find_path(SHIZUKU_GLES2_INCLUDE GLES2/gl2.h)
find_library(SHIZUKU_EGL_LIB EGL)
find_library(SHIZUKU_GLES2_LIB GLESv2)
if(NOT SHIZUKU_EGL_INCLUDE OR NOT SHIZUKU_GLES2_INCLUDE OR NOT SHIZUKU_EGL_LIB OR NOT SHIZUKU_GLES2_LIB)
  message(FATAL_ERROR "EGL/GLES 2.0 not found (apt-get install libegl-dev libgles-dev), "
                      "or configure with -DSHIZUKU_WITH_GLES=OFF for a core-only build")
endif()
