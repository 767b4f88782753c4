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

#include "platform/display/display.h"
#include "platform/display/display_egl.h"

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

namespace shizuku {
namespace {

struct Surfaceless {
  bool open;
  EglState egl;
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
  Egl_Close(&g_s.egl);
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
  g_s.egl = Egl_Empty();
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
  EglState& e = g_s.egl;
  e.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (const char* what = Egl_InitAndChoose(&e, EGL_PBUFFER_BIT, 24, o.samples, 0)) {
    return Fail(out, error, n, what);
  }
  const EGLint surface_attribs[] = {EGL_WIDTH, o.width, EGL_HEIGHT, o.height, EGL_NONE};
  e.surface = eglCreatePbufferSurface(e.display, e.config, surface_attribs);
  if (e.surface == EGL_NO_SURFACE) return Fail(out, error, n, "cannot create a pbuffer");
  if (const char* what = Egl_MakeCurrent(&e)) return Fail(out, error, n, what);
  g_s.scratch = static_cast<uint8_t*>(malloc(static_cast<size_t>(o.width) * o.height * 4));
  if (g_s.scratch == nullptr) return Fail(out, error, n, "out of memory");
  out->name = "surfaceless";
  out->width = o.width;
  out->height = o.height;
  out->samples = g_s.egl.samples;
  out->poll = Poll;
  out->swap = Swap;
  out->read_rgb = ReadRgb;
  out->close = Close;
  out->impl = &g_s;
  return true;
}

}  // namespace shizuku
