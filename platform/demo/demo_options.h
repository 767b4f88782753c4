// shizuku-demo's command line (getopt_long through platform/common/cli.h): every option, its
// default and its check. Bad input is one line on standard error and exit status 2.
#pragma once

#include "platform/input/input_tracker.h"
#include "render_gles/renderer.h"

namespace shizuku {

struct DemoOptions {
  const char* scene = "lab";
  const char* platform = "auto";  ///< a display backend's name (Display_Open)
  int frames = -1;                ///< headless: frames over the run; window: quit after
  const char* out = nullptr;
  int width = 640, height = 480;
  double seconds = -1;
  long steps = -1;  ///< --steps: exactly this many steps, as fast as they go (-1: by time)
  const char* model = nullptr;
  const char* real = "fixed";
  const char* record = nullptr;
  const char* input = nullptr;
  bool loop = false;
  bool bench = false;
  /// --falling metaballs: falling liquid drawn by marching cubes (metaballs.h), not the
  /// model's own envelope or quads.
  bool metaballs = false;
  int mc_cell_um = 1000;   ///< --mc-cell: the marching-cubes cell, µm
  int compare_per_ml = 0;  ///< --compare-models N: key-particle vs conventional at N per mL
  bool hud = true;
  RenderLayers layers;  ///< --layers
  int msaa = 0;
  const char* touch = nullptr;
  const char* touch_replay = nullptr;  ///< --touch-replay: an evemu recording
  const char* tracker = nullptr;
  TrackerConfig tracker_config;
  TrackerCalibration calibration;
};

/// --help and --list print and exit 0; anything wrong exits 2 with one line.
DemoOptions DemoOptions_Parse(int argc, char** argv);

}  // namespace shizuku
