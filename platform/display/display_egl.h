// The EGL steps the three EGL backends share (display_egl.cpp): initialise a display,
// choose an OpenGL ES 2.0 config, make a context current, tear it all down. Each backend
// gets its EGLDisplay from its own native display (none, X11, GBM) and makes its own
// surface (pbuffer or window); the rest is here, once.
#pragma once

#include <EGL/egl.h>

namespace shizuku {

struct EglState {
  EGLDisplay display;
  EGLConfig config;
  EGLSurface surface;  ///< made by the backend with `config`
  EGLContext context;
  int samples;  ///< multisampling of the chosen config (0: none)
};

/// Every handle empty (EGL_NO_DISPLAY, ...).
EglState Egl_Empty();

/// eglInitialize on `e->display`, the OpenGL ES API, and a config for `surface_bit`
/// (EGL_PBUFFER_BIT, EGL_WINDOW_BIT) rendering ES 2.0 with 8-bit RGB, `depth_bits` of depth
/// and `samples` samples (retried without multisampling when none has them); when
/// `native_visual` is not 0, the config's EGL_NATIVE_VISUAL_ID must equal it (GBM formats).
/// Returns null, or what failed (a phrase for a one-line message).
const char* Egl_InitAndChoose(EglState* e, EGLint surface_bit, int depth_bits, int samples,
                              EGLint native_visual);

/// An ES 2.0 context for `e->config`, made current with `e->surface`. Null, or what failed.
const char* Egl_MakeCurrent(EglState* e);

/// Releases the context, destroys the surface and the context, terminates the display
/// (Platform_EglTerminate) and empties `e`. Safe on a partly made or empty state.
void Egl_Close(EglState* e);

}  // namespace shizuku
