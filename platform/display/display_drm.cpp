// Platform: DRM/KMS + GBM, full screen without a desktop (boards such as the Raspberry Pi).
//
// What: as kmscube does it — the first DRM card with a connected display (or the card
// given as PlatformOptions::device), its preferred mode, encoder -> CRTC; a GBM surface
// (XRGB8888, scan-out + rendering), EGL on EGL_PLATFORM_GBM_KHR with the config whose
// native visual is the GBM format; each frame: swap, lock the front buffer, make it a
// framebuffer (drmModeAddFB2, kept with the buffer), set the CRTC once, then page flips
// waited for with drmHandleEvent. The previous CRTC is restored on close.
// Limits: no input events here (use --touch for a touch screen, Ctrl-C to quit); the size
// is the display's mode, not PlatformOptions::width/height.
// Needs: libdrm, libgbm, a KMS driver and permission to open /dev/dri/card* (group video).
// Built when CMake finds libdrm and libgbm (SHIZUKU_HAVE_DRM).
#include <cstdio>

#include "platform/display/display.h"
#include "platform/display/display_egl.h"

#if SHIZUKU_HAVE_DRM

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES2/gl2.h>
#include <fcntl.h>
#include <gbm.h>
#include <poll.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace shizuku {
namespace {

struct DrmState {
  bool open;
  int fd;
  uint32_t connector_id, crtc_id;
  drmModeModeInfo mode;
  drmModeCrtc* saved_crtc;
  gbm_device* gbm;
  gbm_surface* surface;
  gbm_bo* previous;
  bool crtc_set;
  EglState egl;
  uint8_t* scratch;
};
DrmState g_d;

void DestroyFb(gbm_bo* bo, void* data) {
  const uint32_t fb = static_cast<uint32_t>(reinterpret_cast<uintptr_t>(data));
  if (fb != 0) drmModeRmFB(gbm_device_get_fd(gbm_bo_get_device(bo)), fb);
}

uint32_t FbFor(gbm_bo* bo) {
  void* data = gbm_bo_get_user_data(bo);
  if (data != nullptr) return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(data));
  const uint32_t handles[4] = {gbm_bo_get_handle(bo).u32, 0, 0, 0};
  const uint32_t pitches[4] = {gbm_bo_get_stride(bo), 0, 0, 0};
  const uint32_t offsets[4] = {0, 0, 0, 0};
  uint32_t fb = 0;
  if (drmModeAddFB2(g_d.fd, gbm_bo_get_width(bo), gbm_bo_get_height(bo), GBM_FORMAT_XRGB8888,
                    handles, pitches, offsets, &fb, 0) != 0) {
    return 0;
  }
  gbm_bo_set_user_data(bo, reinterpret_cast<void*>(static_cast<uintptr_t>(fb)), DestroyFb);
  return fb;
}

void PageFlipped(int, unsigned, unsigned, unsigned, void* data) {
  *static_cast<bool*>(data) = false;
}

bool Poll(Platform*, PlatformEvent*) {
  return false;
}

void Swap(Platform*) {
  eglSwapBuffers(g_d.egl.display, g_d.egl.surface);
  gbm_bo* bo = gbm_surface_lock_front_buffer(g_d.surface);
  if (bo == nullptr) return;
  const uint32_t fb = FbFor(bo);
  if (fb == 0) {
    gbm_surface_release_buffer(g_d.surface, bo);
    return;
  }
  if (!g_d.crtc_set) {
    if (drmModeSetCrtc(g_d.fd, g_d.crtc_id, fb, 0, 0, &g_d.connector_id, 1, &g_d.mode) == 0) {
      g_d.crtc_set = true;
    }
  } else {
    bool waiting = true;
    if (drmModePageFlip(g_d.fd, g_d.crtc_id, fb, DRM_MODE_PAGE_FLIP_EVENT, &waiting) == 0) {
      drmEventContext ctx{};
      ctx.version = 2;
      ctx.page_flip_handler = PageFlipped;
      while (waiting) {
        struct pollfd p = {g_d.fd, POLLIN, 0};
        if (poll(&p, 1, 1000) <= 0) break;
        drmHandleEvent(g_d.fd, &ctx);
      }
    }
  }
  if (g_d.previous != nullptr) gbm_surface_release_buffer(g_d.surface, g_d.previous);
  g_d.previous = bo;
}

bool ReadRgb(Platform* p, uint8_t* rgb) {
  return Platform_ReadRgb(p->width, p->height, rgb, g_d.scratch);
}

void Close(Platform* p) {
  if (!g_d.open) return;
  Egl_Close(&g_d.egl);
  if (g_d.saved_crtc != nullptr) {
    drmModeCrtc* c = g_d.saved_crtc;
    drmModeSetCrtc(g_d.fd, c->crtc_id, c->buffer_id, c->x, c->y, &g_d.connector_id, 1, &c->mode);
    drmModeFreeCrtc(c);
  }
  if (g_d.previous != nullptr) gbm_surface_release_buffer(g_d.surface, g_d.previous);
  if (g_d.surface != nullptr) gbm_surface_destroy(g_d.surface);
  if (g_d.gbm != nullptr) gbm_device_destroy(g_d.gbm);
  if (g_d.fd >= 0) close(g_d.fd);
  free(g_d.scratch);
  g_d = DrmState{};
  g_d.fd = -1;
  if (p != nullptr) p->impl = nullptr;
}

bool Fail(Platform* p, char* error, size_t n, const char* what) {
  snprintf(error, n, "drm: %s", what);
  Close(p);
  return false;
}

// The first card (or `path`) that has a connected connector with a mode.
int OpenCard(const char* path, char* why, size_t n) {
  if (path != nullptr) {
    const int fd = open(path, O_RDWR | O_CLOEXEC);
    if (fd < 0) snprintf(why, n, "cannot open %s: %s", path, strerror(errno));
    return fd;
  }
  drmDevicePtr devices[16];
  const int count = drmGetDevices2(0, devices, 16);
  if (count <= 0) {
    snprintf(why, n, "no DRM device found (no /dev/dri/card*; this backend needs a KMS driver)");
    return -1;
  }
  int found = -1;
  snprintf(why, n, "no DRM card with a connected display");
  for (int i = 0; i < count && found < 0; ++i) {
    if ((devices[i]->available_nodes & (1 << DRM_NODE_PRIMARY)) == 0) continue;
    const char* node = devices[i]->nodes[DRM_NODE_PRIMARY];
    const int fd = open(node, O_RDWR | O_CLOEXEC);
    if (fd < 0) {
      snprintf(why, n, "cannot open %s: %s", node, strerror(errno));
      continue;
    }
    // A card counts only with a display connected to it (a board may have a render-only
    // or disconnected card first).
    drmModeRes* res = drmModeGetResources(fd);
    bool connected = false;
    for (int k = 0; res != nullptr && k < res->count_connectors && !connected; ++k) {
      drmModeConnector* c = drmModeGetConnector(fd, res->connectors[k]);
      connected = c != nullptr && c->connection == DRM_MODE_CONNECTED && c->count_modes > 0;
      if (c != nullptr) drmModeFreeConnector(c);
    }
    if (res != nullptr) drmModeFreeResources(res);
    if (connected) {
      found = fd;
    } else {
      close(fd);
    }
  }
  drmFreeDevices(devices, count);
  return found;
}

}  // namespace

bool Platform_OpenDrm(const PlatformOptions& o, Platform* out, char* error, size_t n) {
  if (g_d.open) {
    snprintf(error, n, "drm: already open");
    return false;
  }
  *out = Platform{};
  g_d = DrmState{};
  g_d.open = true;
  g_d.fd = -1;
  g_d.egl = Egl_Empty();
  char why[200];
  g_d.fd = OpenCard(o.device, why, sizeof why);
  if (g_d.fd < 0) return Fail(out, error, n, why);
  drmModeRes* res = drmModeGetResources(g_d.fd);
  if (res == nullptr) return Fail(out, error, n, "the card has no KMS resources");
  drmModeConnector* conn = nullptr;
  for (int i = 0; i < res->count_connectors && conn == nullptr; ++i) {
    drmModeConnector* c = drmModeGetConnector(g_d.fd, res->connectors[i]);
    if (c != nullptr && c->connection == DRM_MODE_CONNECTED && c->count_modes > 0) {
      conn = c;
    } else if (c != nullptr) {
      drmModeFreeConnector(c);
    }
  }
  if (conn == nullptr) {
    drmModeFreeResources(res);
    return Fail(out, error, n, "no connected display");
  }
  int best = 0, best_area = 0;
  for (int i = 0; i < conn->count_modes; ++i) {
    const drmModeModeInfo& m = conn->modes[i];
    if (m.type & DRM_MODE_TYPE_PREFERRED) {
      best = i;
      break;
    }
    const int area = m.hdisplay * m.vdisplay;
    if (area > best_area) best_area = area, best = i;
  }
  g_d.mode = conn->modes[best];
  g_d.connector_id = conn->connector_id;
  drmModeEncoder* enc =
      conn->encoder_id != 0 ? drmModeGetEncoder(g_d.fd, conn->encoder_id) : nullptr;
  if (enc != nullptr) {
    g_d.crtc_id = enc->crtc_id;
    drmModeFreeEncoder(enc);
  }
  for (int i = 0; i < conn->count_encoders && g_d.crtc_id == 0; ++i) {
    drmModeEncoder* e = drmModeGetEncoder(g_d.fd, conn->encoders[i]);
    if (e == nullptr) continue;
    for (int k = 0; k < res->count_crtcs; ++k) {
      if (e->possible_crtcs & (1u << k)) {
        g_d.crtc_id = res->crtcs[k];
        break;
      }
    }
    drmModeFreeEncoder(e);
  }
  drmModeFreeConnector(conn);
  drmModeFreeResources(res);
  if (g_d.crtc_id == 0) return Fail(out, error, n, "no CRTC for the display");
  g_d.saved_crtc = drmModeGetCrtc(g_d.fd, g_d.crtc_id);
  const int w = g_d.mode.hdisplay, h = g_d.mode.vdisplay;
  g_d.gbm = gbm_create_device(g_d.fd);
  if (g_d.gbm == nullptr) return Fail(out, error, n, "gbm_create_device failed");
  g_d.surface = gbm_surface_create(g_d.gbm, static_cast<uint32_t>(w), static_cast<uint32_t>(h),
                                   GBM_FORMAT_XRGB8888, GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
  if (g_d.surface == nullptr) return Fail(out, error, n, "gbm_surface_create failed");
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) return Fail(out, error, n, "no eglGetPlatformDisplayEXT");
  EglState& e = g_d.egl;
  e.display = get_display(EGL_PLATFORM_GBM_KHR, g_d.gbm, nullptr);
  if (const char* what =
          Egl_InitAndChoose(&e, EGL_WINDOW_BIT, 16, 0, static_cast<EGLint>(GBM_FORMAT_XRGB8888))) {
    return Fail(out, error, n, what);
  }
  e.surface = eglCreateWindowSurface(e.display, e.config,
                                     reinterpret_cast<EGLNativeWindowType>(g_d.surface), nullptr);
  if (e.surface == EGL_NO_SURFACE) return Fail(out, error, n, "cannot create the surface");
  if (const char* what = Egl_MakeCurrent(&e)) return Fail(out, error, n, what);
  g_d.scratch = static_cast<uint8_t*>(malloc(static_cast<size_t>(w) * h * 4));
  if (g_d.scratch == nullptr) return Fail(out, error, n, "out of memory");
  out->name = "drm";
  out->width = w;
  out->height = h;
  out->samples = g_d.egl.samples;
  out->poll = Poll;
  out->swap = Swap;
  out->read_rgb = ReadRgb;
  out->close = Close;
  out->impl = &g_d;
  return true;
}

}  // namespace shizuku

#else  // !SHIZUKU_HAVE_DRM

namespace shizuku {

bool Platform_OpenDrm(const PlatformOptions&, Platform*, char* error, size_t n) {
  snprintf(error, n, "drm: this build has no DRM/KMS backend (libdrm-dev, libgbm-dev not found)");
  return false;
}

}  // namespace shizuku

#endif
