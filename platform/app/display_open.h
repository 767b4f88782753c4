// The one place that maps a display backend's name onto its Open function.
#pragma once

#include <cstddef>

#include "platform/display/display.h"

namespace shizuku {

/// True for the names Display_Open takes: auto, x11, drm, surfaceless, headless (the same
/// as surfaceless).
bool Display_IsBackend(const char* name);

/// Opens the backend `name`. "auto" opens an X11 window when DISPLAY is set and its server
/// answers, else surfaceless; it then still succeeds, with the reason it fell back in
/// `error` (empty when nothing fell back). On failure, false and a one-line reason.
bool Display_Open(const char* name, const PlatformOptions& options, Platform* out, char* error,
                  size_t error_size);

}  // namespace shizuku
