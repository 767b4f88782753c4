// Platform: an X11 window (Xlib) with an EGL window surface.
//
// What: a resizable window titled with the scene; mouse buttons, motion, the wheel (buttons
// 4 and 5) and keys become PlatformEvents; closing the window is kQuit. Works on a desktop
// and under Xvfb (xvfb-run -a -s "-screen 0 640x480x24").
// Limits: one window; keys are reported as lower-case ASCII or PlatformKey (no text input).
// Needs: libX11 and EGL with EGL_EXT_platform_x11 or eglGetDisplay on an X display (Mesa).
// Built when CMake finds Xlib (SHIZUKU_HAVE_X11); otherwise Open says it was not built.
#include <cstdio>

#include "platform/display/display.h"
#include "platform/display/display_egl.h"

#if SHIZUKU_HAVE_X11

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES2/gl2.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <cstdlib>
#include <cstring>

namespace shizuku {
namespace {

struct X11State {
  bool open;
  Display* display;
  Window window;
  Colormap colormap;
  Atom wm_delete;
  EglState egl;
  uint8_t* scratch;
  int scratch_w, scratch_h;
};
X11State g_x;

int KeyOf(KeySym k) {
  switch (k) {
    case XK_Tab:
    case XK_ISO_Left_Tab:
      return kKeyTab;
    case XK_Return:
      return kKeyReturn;
    case XK_Escape:
      return kKeyEscape;
    case XK_Left:
      return kKeyLeft;
    case XK_Right:
      return kKeyRight;
    case XK_Up:
      return kKeyUp;
    case XK_Down:
      return kKeyDown;
    default:
      break;
  }
  if (k >= XK_space && k <= XK_asciitilde) {
    int c = static_cast<int>(k);
    if (c >= 'A' && c <= 'Z') c += 'a' - 'A';
    return c;
  }
  return 0;
}

bool Poll(Platform* p, PlatformEvent* e) {
  while (XPending(g_x.display) > 0) {
    XEvent ev;
    XNextEvent(g_x.display, &ev);
    *e = PlatformEvent{};
    switch (ev.type) {
      case ButtonPress:
      case ButtonRelease:
        e->x = ev.xbutton.x, e->y = ev.xbutton.y;
        if (ev.xbutton.button == Button4 || ev.xbutton.button == Button5) {
          if (ev.type == ButtonRelease) continue;
          e->type = PlatformEventType::kWheel;
          e->wheel = ev.xbutton.button == Button4 ? 1 : -1;
          return true;
        }
        e->type =
            ev.type == ButtonPress ? PlatformEventType::kButtonDown : PlatformEventType::kButtonUp;
        e->button = static_cast<int>(ev.xbutton.button);
        return true;
      case MotionNotify:
        e->type = PlatformEventType::kMotion;
        e->x = ev.xmotion.x, e->y = ev.xmotion.y;
        return true;
      case KeyPress: {
        const int key = KeyOf(XLookupKeysym(&ev.xkey, 0));
        if (key == 0) continue;
        e->type = PlatformEventType::kKeyDown;
        e->key = key;
        return true;
      }
      case ConfigureNotify:
        if (ev.xconfigure.width != p->width || ev.xconfigure.height != p->height) {
          p->width = ev.xconfigure.width, p->height = ev.xconfigure.height;
          e->type = PlatformEventType::kResize;
          e->x = p->width, e->y = p->height;
          return true;
        }
        continue;
      case ClientMessage:
        if (static_cast<Atom>(ev.xclient.data.l[0]) == g_x.wm_delete) {
          e->type = PlatformEventType::kQuit;
          return true;
        }
        continue;
      default:
        continue;
    }
  }
  return false;
}

void Swap(Platform*) {
  eglSwapBuffers(g_x.egl.display, g_x.egl.surface);
}

bool ReadRgb(Platform* p, uint8_t* rgb) {
  if (g_x.scratch == nullptr || g_x.scratch_w != p->width || g_x.scratch_h != p->height) {
    free(g_x.scratch);
    g_x.scratch = static_cast<uint8_t*>(malloc(static_cast<size_t>(p->width) * p->height * 4));
    g_x.scratch_w = p->width, g_x.scratch_h = p->height;
    if (g_x.scratch == nullptr) return false;
  }
  return Platform_ReadRgb(p->width, p->height, rgb, g_x.scratch);
}

void Close(Platform* p) {
  if (!g_x.open) return;
  Egl_Close(&g_x.egl);
  if (g_x.display != nullptr) {
    if (g_x.window != 0) XDestroyWindow(g_x.display, g_x.window);
    if (g_x.colormap != 0) XFreeColormap(g_x.display, g_x.colormap);
    XCloseDisplay(g_x.display);
  }
  free(g_x.scratch);
  g_x = X11State{};
  if (p != nullptr) p->impl = nullptr;
}

bool Fail(Platform* p, char* error, size_t n, const char* what) {
  snprintf(error, n, "x11: %s (%s)", what, Platform_EglErrorName(eglGetError()));
  Close(p);
  return false;
}

}  // namespace

bool Platform_OpenX11(const PlatformOptions& o, Platform* out, char* error, size_t n) {
  if (g_x.open) {
    snprintf(error, n, "x11: already open");
    return false;
  }
  *out = Platform{};
  g_x = X11State{};
  g_x.open = true;
  g_x.egl = Egl_Empty();
  const char* name = getenv("DISPLAY");
  if (name == nullptr || name[0] == 0) {
    snprintf(error, n, "x11: DISPLAY is not set");
    Close(out);
    return false;
  }
  g_x.display = XOpenDisplay(nullptr);
  if (g_x.display == nullptr) {
    snprintf(error, n, "x11: cannot open display '%s'", name);
    Close(out);
    return false;
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  EglState& e = g_x.egl;
  if (get_display != nullptr && client != nullptr &&
      strstr(client, "EGL_EXT_platform_x11") != nullptr) {
    e.display = get_display(EGL_PLATFORM_X11_EXT, g_x.display, nullptr);
  } else {
    e.display = eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(g_x.display));
  }
  if (const char* what = Egl_InitAndChoose(&e, EGL_WINDOW_BIT, 24, o.samples, 0)) {
    return Fail(out, error, n, what);
  }
  EGLint visual_id = 0;
  eglGetConfigAttrib(e.display, e.config, EGL_NATIVE_VISUAL_ID, &visual_id);
  XVisualInfo templ{};
  templ.visualid = static_cast<VisualID>(visual_id);
  int nvis = 0;
  XVisualInfo* vis = XGetVisualInfo(g_x.display, VisualIDMask, &templ, &nvis);
  if (vis == nullptr) return Fail(out, error, n, "no X visual for the EGL config");
  const Window root = RootWindow(g_x.display, vis->screen);
  g_x.colormap = XCreateColormap(g_x.display, root, vis->visual, AllocNone);
  XSetWindowAttributes wa{};
  wa.colormap = g_x.colormap;
  wa.background_pixel = 0;
  wa.border_pixel = 0;
  wa.event_mask = KeyPressMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask |
                  StructureNotifyMask | ExposureMask;
  g_x.window =
      XCreateWindow(g_x.display, root, 0, 0, static_cast<unsigned>(o.width),
                    static_cast<unsigned>(o.height), 0, vis->depth, InputOutput, vis->visual,
                    CWBackPixel | CWBorderPixel | CWColormap | CWEventMask, &wa);
  XFree(vis);
  XStoreName(g_x.display, g_x.window, o.title);
  g_x.wm_delete = XInternAtom(g_x.display, "WM_DELETE_WINDOW", False);
  XSetWMProtocols(g_x.display, g_x.window, &g_x.wm_delete, 1);
  XMapWindow(g_x.display, g_x.window);
  // Wait until the window is mapped, so that the first frame is seen and input goes to it.
  for (;;) {
    XEvent ev;
    XNextEvent(g_x.display, &ev);
    if (ev.type == MapNotify && ev.xmap.window == g_x.window) break;
  }
  e.surface = eglCreateWindowSurface(e.display, e.config,
                                     static_cast<EGLNativeWindowType>(g_x.window), nullptr);
  if (e.surface == EGL_NO_SURFACE) return Fail(out, error, n, "cannot create a window surface");
  if (const char* what = Egl_MakeCurrent(&e)) return Fail(out, error, n, what);
  eglSwapInterval(e.display, o.vsync ? 1 : 0);
  out->name = "x11";
  out->width = o.width;
  out->height = o.height;
  out->samples = g_x.egl.samples;
  out->poll = Poll;
  out->swap = Swap;
  out->read_rgb = ReadRgb;
  out->close = Close;
  out->impl = &g_x;
  return true;
}

}  // namespace shizuku

#else  // !SHIZUKU_HAVE_X11

namespace shizuku {

bool Platform_OpenX11(const PlatformOptions&, Platform*, char* error, size_t n) {
  snprintf(error, n, "x11: this build has no X11 backend (libx11-dev was not found)");
  return false;
}

}  // namespace shizuku

#endif
