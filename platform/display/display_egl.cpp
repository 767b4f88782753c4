// Helpers shared by the EGL backends: reading the frame back, EGL error names, and the EGL
// set-up and tear-down they have in common (display_egl.h).
#include "platform/display/display_egl.h"

#include <EGL/egl.h>
#include <GLES2/gl2.h>

#include <cstdlib>

#include "platform/display/display.h"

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

EglState Egl_Empty() {
  return EglState{EGL_NO_DISPLAY, nullptr, EGL_NO_SURFACE, EGL_NO_CONTEXT, 0};
}

const char* Egl_InitAndChoose(EglState* e, EGLint surface_bit, int depth_bits, int samples,
                              EGLint native_visual) {
  if (e->display == EGL_NO_DISPLAY) return "no EGL display";
  if (!eglInitialize(e->display, nullptr, nullptr)) return "eglInitialize failed";
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return "no OpenGL ES API";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const EGLint s = attempt == 0 ? samples : 0;
    if (attempt == 1 && samples == 0) break;
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              surface_bit,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_ES2_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_DEPTH_SIZE,
                              depth_bits,
                              EGL_SAMPLE_BUFFERS,
                              s > 0 ? 1 : 0,
                              EGL_SAMPLES,
                              s,
                              EGL_NONE};
    EGLConfig configs[64];
    EGLint count = 0;
    if (!eglChooseConfig(e->display, attribs, configs, 64, &count)) count = 0;
    for (EGLint i = 0; i < count; ++i) {
      EGLint id = 0;
      if (native_visual == 0 ||
          (eglGetConfigAttrib(e->display, configs[i], EGL_NATIVE_VISUAL_ID, &id) &&
           id == native_visual)) {
        e->config = configs[i];
        EGLint got = 0;
        e->samples = eglGetConfigAttrib(e->display, e->config, EGL_SAMPLES, &got) ? got : 0;
        return nullptr;
      }
    }
  }
  return native_visual != 0 ? "no OpenGL ES 2.0 config of the native format"
                            : "no OpenGL ES 2.0 config";
}

const char* Egl_MakeCurrent(EglState* e) {
  const EGLint attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  e->context = eglCreateContext(e->display, e->config, EGL_NO_CONTEXT, attribs);
  if (e->context == EGL_NO_CONTEXT) return "cannot create an ES 2 context";
  if (!eglMakeCurrent(e->display, e->surface, e->surface, e->context)) {
    return "eglMakeCurrent failed";
  }
  return nullptr;
}

void Egl_Close(EglState* e) {
  if (e->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(e->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (e->surface != EGL_NO_SURFACE) eglDestroySurface(e->display, e->surface);
    if (e->context != EGL_NO_CONTEXT) eglDestroyContext(e->display, e->context);
    Platform_EglTerminate(e->display);
  }
  *e = Egl_Empty();
}

}  // namespace shizuku
