// The demo as an app (platform/app/app.h): its whole state in one struct, and the callbacks
// that run it. init builds the renderer and the first run; each frame is a frame of the run
// (demo_run.h: a window frame steps its real time, a headless one steps to the next of the
// frames spread over the run and writes it); event turns input into commands (demo_input.h);
// cleanup prints the report and closes. --compare-models runs the scene many times, one run
// after another, frame by frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "platform/app/app.h"
#include "platform/bench/compare_models.h"
#include "platform/demo/demo_commands.h"
#include "platform/demo/demo_frames.h"
#include "platform/demo/demo_hud.h"
#include "platform/demo/demo_input.h"
#include "platform/demo/demo_options.h"
#include "platform/demo/demo_stats.h"
#include "render_gles/render_frame.h"
#include "render_gles/renderer.h"
#include "shizuku/step_clock.h"
#include "shizuku/world.h"

namespace shizuku {

/// A window frame's real time is covered by whole steps, at most this many (the rest is
/// carried to the next frame, the time beyond the cap dropped and counted).
constexpr int kMaxStepsPerFrame = 8;
/// The world's memory: the conventional model at N = 40 is the biggest.
constexpr size_t kDemoWorldBytes = 8 << 20;
/// --falling metaballs: the marching cubes' scratch at their default knobs (but the cell) in
/// every scalar type the demo runs: 24.1 MiB (double's), 12.7 MiB in the browser's Fixed-only
/// build, taken from the heap only by a run that draws them (--falling metaballs or
/// --compare-models). Metaballs_BricksThatFit sizes the bricks to it.
#if defined(SHIZUKU_DEMO_FIXED_ONLY)
constexpr size_t kDemoMetaballBytes = Metaballs_ScratchBytes<Fixed>(Metaballs_DefaultDesc());
#else
constexpr size_t kDemoMetaballBytes = Metaballs_ScratchBytes<double>(Metaballs_DefaultDesc());
#endif

struct DemoApp {
  DemoOptions options;
  /// The scene the world is built from: as loaded, with --model; `m`, `s` and
  /// --compare-models change its model and splashes (the renderer is sized apart from it).
  SceneDesc scene;
  Platform* display;
  Renderer* renderer;
  bool headless;
  DemoInput input;
  CommandQueue commands;
  DemoStats stats;
  FrameFiles files;  ///< --out (headless: shizuku-frames by default)
  ContactSheet contact;
  HudText hud;
  bool comparing;
  CompareModels compare;

  // The run: one world (of the scalar type --real chose) in the app's own memory.
  World<Fixed> world_fixed;
  World<float> world_float;
  World<double> world_double;
  alignas(16) unsigned char world_buffer[kDemoWorldBytes];
  PuddleState puddle;
  MeshBuffer mesh;  ///< over the renderer's buffer for the falling liquid
  RenderFrame frame;
  RenderDyeGrids dye_grids;  ///< with `color`: the dye grids as drawn, kept between frames
  /// The falling liquid by marching cubes: --falling metaballs, or a comparison's run of it
  /// (compare.metaballs); its knobs and scratch.
  bool draw_metaballs;
  RenderMetaballs metaballs;
  std::unique_ptr<std::max_align_t[]> metaball_scratch;  ///< kDemoMetaballBytes, or none
  size_t metaball_bytes;
  bool running;         ///< a run has begun and not yet been reported
  int64_t step;         ///< steps since the run began (input logs count them)
  int64_t total_steps;  ///< -1: until quit
  int planned_frames;   ///< headless: frames spread over the run
  int frame_index;      ///< frames made in this run
  StepClock clock{60, kMaxStepsPerFrame};
  int64_t start_ns, frame_start_ns;
  /// Pose, rod and tap commands the world refused (no such container, rod or tap, not
  /// movable): each kind noted once when it first happens, and counted for the end of the
  /// run (skipped_poses counts the rod poses too; skipped_rod_poses those alone).
  uint64_t skipped_poses, skipped_taps, skipped_rod_poses;
  int status;  ///< the exit status so far
};

/// The scene (a file or a built-in), --model, and the input the world will take, from
/// app->options. False after one line on stderr (the exit status is then 2).
bool DemoApp_Prepare(DemoApp* app);
/// The app's callbacks, for the scalar type `app->options.real` (--compare-models: fixed).
/// Built with SHIZUKU_DEMO_FIXED_ONLY (the browser's build: a third of the code) always
/// Fixed's.
App DemoApp_Callbacks(DemoApp* app);

}  // namespace shizuku
