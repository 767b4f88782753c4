// An app as four callbacks, and the loop that calls them (sokol_app's shape): the platform
// owns the loop, the app keeps its state in its own struct and never blocks in a callback,
// so that the same app can run in a window, headless, and in a browser, where the browser
// calls `frame` once per animation frame (emscripten_request_animation_frame_loop) instead of
// App_Run's loop.
//
//   init     once, with the display open and its GLES 2.0 context current
//   event    for each input event of the display, before the frame it belongs to
//   frame    once per frame: simulate, draw (the platform swaps afterwards)
//   cleanup  once, before the display closes (the context still current); gives the exit
//            status
#pragma once

#include <cstdint>

#include "platform/display/display.h"

namespace shizuku {

struct App {
  void* user;  ///< the app's state, passed to every callback
  /// False: the app cannot start (it has said why); cleanup still runs.
  bool (*init)(void* user, Platform* display);
  /// False: stop after this frame (the app is done, or was asked to quit).
  bool (*frame)(void* user);
  void (*event)(void* user, const PlatformEvent& event);
  /// The program's exit status.
  int (*cleanup)(void* user);
};

struct AppDesc {
  const char* program = "shizuku";  ///< the prefix of messages on standard error
  const char* backend = "auto";     ///< a display backend by name (Display_Open)
  PlatformOptions display;          ///< size, title, multisampling, DRM card, vsync
  int64_t frames = 0;               ///< stop after this many frames; 0: until the app stops
};

/// Opens the display `desc.backend` names, then init, then per frame: the display's events
/// to `event`, `frame`, swap; until `frame` returns false, `desc.frames` frames are done or
/// SIGINT/SIGTERM arrives; then cleanup and the display closes. Headless (surfaceless) the
/// same loop runs as fast as frames are made: there are no events and swap does nothing.
/// Returns cleanup's status, or 1 when the display cannot be opened (one line on stderr).
int App_Run(const App& app, const AppDesc& desc);

/// SIGINT or SIGTERM arrived during App_Run: an app doing much work in one frame (many
/// steps) checks it to stop early.
bool App_StopRequested();

}  // namespace shizuku
