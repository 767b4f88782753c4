// shizuku-demo: runs a scene in a window (X11, or DRM/KMS on a board), or headless writing
// PNG frames and a contact sheet. Links the core, render_gles and the platform backends.
//
// The demo is an app (demo_app.h): this file reads the command line and the scene, fills the
// app's state and hands it to the platform's loop (platform/app/app.h), which opens the
// display the options name and calls the app's init / event / frame / cleanup.
//
// The simulation runs at the scene's fixed step rate; a window frame of any length is
// covered by whole steps (at most kMaxStepsPerFrame; the remainder is carried to the next
// frame). Headless, the scene's duration is simulated and N frames are drawn spread evenly
// over it (the first shows the start, the last the end).
#include <cstdio>
#include <cstring>

#include "platform/app/app.h"
#include "platform/common/scene_load.h"
#include "platform/demo/demo_app.h"

namespace shizuku {
namespace {

// The scene, --model, and the input the world will take. False after one line on stderr.
bool Prepare(DemoApp* a) {
  const DemoOptions& o = a->options;
  char message[512];
  if (!Scene_LoadArg(o.scene, &a->scene, message, sizeof message)) {
    fprintf(stderr, "shizuku-demo: %s\n", message);
    return false;
  }
  if (o.model != nullptr) {
    const bool conventional = strcmp(o.model, "conventional") == 0;
    a->scene.model = conventional ? ModelKind::kConventional : ModelKind::kKey;
  }
  if (o.compare_per_ml > 0) {
    const int most = CompareModels_LargestPerMl(a->scene, kDemoWorldBytes);
    if (o.compare_per_ml > most) {
      fprintf(stderr,
              "shizuku-demo: --compare-models: '%d' is more than scene '%s' takes (at most %d: "
              "the conventional run's particles must fit the world's buffer and be drawn)\n",
              o.compare_per_ml, a->scene.name, most);
      return false;
    }
  }
  Control_Init(&a->input.control, a->scene);
  a->input.hud = o.hud;
  a->input.calibration = o.calibration;
  if (o.input != nullptr) {
    // Checked whole now, before a display opens: a bad log is one line and exit status 2.
    if (!CommandQueue_OpenReplay(&a->commands, o.input, a->scene.name, message, sizeof message)) {
      fprintf(stderr, "shizuku-demo: %s\n", message);
      return false;
    }
    a->input.replay = o.input;
  }
  return true;
}

}  // namespace
}  // namespace shizuku

int main(int argc, char** argv) {
  using namespace shizuku;
  setvbuf(stdout, nullptr, _IOLBF, 0);
  // The demo's whole state, its 8 MiB world buffer included: one object, not on the stack.
  static DemoApp app;
  app.options = DemoOptions_Parse(argc, argv);
  if (!Prepare(&app)) return 2;
  const DemoOptions& o = app.options;
  char title[128];
  snprintf(title, sizeof title, "shizuku-demo: %s", app.scene.name);
  AppDesc desc;
  desc.program = "shizuku-demo";
  desc.backend = o.bench ? "headless" : o.platform;
  desc.display.width = o.width;
  desc.display.height = o.height;
  desc.display.title = title;
  desc.display.samples = o.msaa;
  // Headless frames are the app's to count (spread over the run); --frames caps a window.
  desc.frames = o.bench || o.frames < 0 ? 0 : o.frames;
  return App_Run(DemoApp_Callbacks(&app), desc);
}
