#include "platform/app/display_open.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shizuku {
namespace {

using OpenFn = bool (*)(const PlatformOptions&, Platform*, char*, size_t);

struct Backend {
  const char* name;
  OpenFn open;
};

constexpr Backend kBackends[] = {
    {"x11", Platform_OpenX11},
    {"drm", Platform_OpenDrm},
    {"surfaceless", Platform_OpenSurfaceless},
    {"headless", Platform_OpenSurfaceless},
};

const Backend* Find(const char* name) {
  for (const Backend& b : kBackends) {
    if (strcmp(b.name, name) == 0) return &b;
  }
  return nullptr;
}

}  // namespace

bool Display_IsBackend(const char* name) {
  return strcmp(name, "auto") == 0 || Find(name) != nullptr;
}

bool Display_Open(const char* name, const PlatformOptions& options, Platform* out, char* error,
                  size_t error_size) {
  if (error_size > 0) error[0] = 0;
  if (strcmp(name, "auto") == 0) {
    const char* x = getenv("DISPLAY");
    if (x == nullptr || x[0] == 0) return Platform_OpenSurfaceless(options, out, error, error_size);
    char why[400];
    if (Platform_OpenX11(options, out, why, sizeof why)) return true;
    if (!Platform_OpenSurfaceless(options, out, error, error_size)) return false;
    snprintf(error, error_size, "no window (%s): running headless", why);
    return true;
  }
  const Backend* b = Find(name);
  if (b == nullptr) {
    snprintf(error, error_size, "'%s' is not a display backend (auto, x11, drm, surfaceless)",
             name);
    return false;
  }
  return b->open(options, out, error, error_size);
}

}  // namespace shizuku
