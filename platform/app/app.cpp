// App_Run: the native loop (a window or headless). A browser build drives App::frame from
// emscripten_request_animation_frame_loop instead and never calls App_Run.
#include "platform/app/app.h"

#include <signal.h>

#include <cstdio>

#include "platform/app/display_open.h"

namespace shizuku {
namespace {

// The only global: a signal handler can set nothing else.
volatile sig_atomic_t g_stop = 0;

void OnStopSignal(int) {
  g_stop = 1;
}

// Runs frames until the app, the frame count or a signal stops them.
void RunFrames(const App& app, const AppDesc& desc, Platform* display) {
  for (int64_t frames = 0; g_stop == 0; ++frames) {
    if (desc.frames > 0 && frames >= desc.frames) break;
    PlatformEvent e;
    while (display->poll(display, &e)) app.event(app.user, e);
    if (!app.frame(app.user)) break;
    display->swap(display);
  }
}

}  // namespace

bool App_StopRequested() {
  return g_stop != 0;
}

int App_Run(const App& app, const AppDesc& desc) {
  Platform display{};
  char error[512];
  if (!Display_Open(desc.backend, desc.display, &display, error, sizeof error)) {
    fprintf(stderr, "%s: %s\n", desc.program, error);
    return 1;
  }
  if (error[0] != 0) fprintf(stderr, "%s: %s\n", desc.program, error);  // auto fell back
  g_stop = 0;
  signal(SIGINT, OnStopSignal);
  signal(SIGTERM, OnStopSignal);
  if (app.init(app.user, &display)) RunFrames(app, desc, &display);
  const int status = app.cleanup(app.user);
  display.close(&display);
  return status;
}

}  // namespace shizuku
