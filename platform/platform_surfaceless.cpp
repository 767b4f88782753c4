// Platform: EGL surfaceless (headless).
//
// What: an OpenGL ES 2.0 context on EGL_PLATFORM_SURFACELESS_MESA with a pbuffer surface of
// the requested size. No display server, no window, no GPU device node: Mesa's llvmpipe
// renders on the CPU. Used by the tests and by `shizuku-demo --headless` (PNG frames).
// Limits: no input events; swap does nothing (the frame is read with read_rgb).
// Needs: libEGL with EGL_EXT_platform_base and EGL_MESA_platform_surfaceless (Mesa).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES2/gl2.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform.h"

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

namespace shizuku {
namespace {

struct Surfaceless {
  bool open;
  EGLDisplay display;
  EGLContext context;
  EGLSurface surface;
  uint8_t* scratch;
};
Surfaceless g_s;

bool Poll(Platform*, PlatformEvent*) {
  return false;
}
void Swap(Platform*) {
  glFlush();
}
bool ReadRgb(Platform* p, uint8_t* rgb) {
  return Platform_ReadRgb(p->width, p->height, rgb, g_s.scratch);
}

void Close(Platform* p) {
  if (!g_s.open) return;
  if (g_s.display != EGL_NO_DISPLAY) {
    eglMakeCurrent(g_s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (g_s.surface != EGL_NO_SURFACE) eglDestroySurface(g_s.display, g_s.surface);
    if (g_s.context != EGL_NO_CONTEXT) eglDestroyContext(g_s.display, g_s.context);
    Platform_EglTerminate(g_s.display);
  }
  free(g_s.scratch);
  g_s = Surfaceless{};
  if (p != nullptr) p->impl = nullptr;
}

bool Fail(Platform* p, char* error, size_t n, const char* what) {
  snprintf(error, n, "surfaceless: %s (%s)", what, Platform_EglErrorName(eglGetError()));
  Close(p);
  return false;
}

}  // namespace

bool Platform_OpenSurfaceless(const PlatformOptions& o, Platform* out, char* error, size_t n) {
  if (g_s.open) {
    snprintf(error, n, "surfaceless: already open");
    return false;
  }
  *out = Platform{};
  g_s = Surfaceless{};
  g_s.open = true;
  g_s.display = EGL_NO_DISPLAY;
  g_s.context = EGL_NO_CONTEXT;
  g_s.surface = EGL_NO_SURFACE;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr || strstr(client, "EGL_MESA_platform_surfaceless") == nullptr) {
    snprintf(error, n,
             "surfaceless: EGL has no EGL_MESA_platform_surfaceless (Mesa's libEGL "
             "is needed: apt-get install libegl-mesa0 libgl1-mesa-dri)");
    Close(out);
    return false;
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) return Fail(out, error, n, "no eglGetPlatformDisplayEXT");
  g_s.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (g_s.display == EGL_NO_DISPLAY) return Fail(out, error, n, "no EGL display");
  if (!eglInitialize(g_s.display, nullptr, nullptr)) {
    return Fail(out, error, n, "eglInitialize failed");
  }
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return Fail(out, error, n, "no OpenGL ES API");
  EGLConfig config = nullptr;
  EGLint count = 0;
  for (int attempt = 0; attempt < 2 && count == 0; ++attempt) {
    const EGLint samples = attempt == 0 ? o.samples : 0;
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_ES2_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_DEPTH_SIZE,
                              24,
                              EGL_SAMPLE_BUFFERS,
                              samples > 0 ? 1 : 0,
                              EGL_SAMPLES,
                              samples,
                              EGL_NONE};
    if (!eglChooseConfig(g_s.display, attribs, &config, 1, &count)) count = 0;
  }
  if (count == 0) return Fail(out, error, n, "no pbuffer config with OpenGL ES 2.0");
  const EGLint surface_attribs[] = {EGL_WIDTH, o.width, EGL_HEIGHT, o.height, EGL_NONE};
  g_s.surface = eglCreatePbufferSurface(g_s.display, config, surface_attribs);
  if (g_s.surface == EGL_NO_SURFACE) return Fail(out, error, n, "cannot create a pbuffer");
  const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  g_s.context = eglCreateContext(g_s.display, config, EGL_NO_CONTEXT, context_attribs);
  if (g_s.context == EGL_NO_CONTEXT) return Fail(out, error, n, "cannot create an ES 2 context");
  if (!eglMakeCurrent(g_s.display, g_s.surface, g_s.surface, g_s.context)) {
    return Fail(out, error, n, "eglMakeCurrent failed");
  }
  g_s.scratch = static_cast<uint8_t*>(malloc(static_cast<size_t>(o.width) * o.height * 4));
  if (g_s.scratch == nullptr) return Fail(out, error, n, "out of memory");
  out->name = "surfaceless";
  out->width = o.width;
  out->height = o.height;
  out->poll = Poll;
  out->swap = Swap;
  out->read_rgb = ReadRgb;
  out->close = Close;
  out->impl = &g_s;
  return true;
}

}  // namespace shizuku
