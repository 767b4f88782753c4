// Helpers shared by the EGL backends: reading the frame back, EGL error names.
#include <EGL/egl.h>
#include <GLES2/gl2.h>

#include <cstdlib>

#include "platform.h"

namespace shizuku {

bool Platform_ReadRgb(int width, int height, uint8_t* rgb, uint8_t* scratch) {
  if (width <= 0 || height <= 0) return false;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // RGBA + UNSIGNED_BYTE is the one read format every GLES 2.0 implementation accepts.
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, scratch);
  if (glGetError() != GL_NO_ERROR) return false;
  for (int y = 0; y < height; ++y) {
    const uint8_t* src = scratch + static_cast<size_t>(height - 1 - y) * width * 4;
    uint8_t* dst = rgb + static_cast<size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return true;
}

const char* Platform_EglErrorName(int code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "unknown EGL error";
  }
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHIZUKU_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SHIZUKU_ASAN 1
#endif

void Platform_EglTerminate(void* display) {
#if SHIZUKU_ASAN
  (void)display;
#else
  eglTerminate(static_cast<EGLDisplay>(display));
#endif
  eglReleaseThread();
}

}  // namespace shizuku
