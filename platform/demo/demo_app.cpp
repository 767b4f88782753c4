#include "platform/demo/demo_app.h"

#include <cstdio>
#include <cstring>

#include "platform/common/scene_load.h"
#include "platform/demo/demo_run.h"

namespace shizuku {
namespace {

// --compare-models: the run just ended counts, then the next begins; after the last, the
// table.
template <class R>
bool NextComparison(DemoApp* a) {
  DemoRun_End<R>(a, false);
  CompareRun run{};
  run.frames = a->stats.frames.count();
  run.frame_median_ms = a->stats.frames.median();
  run.frame_mean_ms = a->stats.frames.mean();
  for (int k = 0; k < 3; ++k) run.falling_ns[k] = a->stats.falling_ns[k];
  run.volume_error_ul = DemoApp_World<R>(a)->Ledger().error_ul;
  run.frames_dropping = a->stats.frames_dropping;
  if (!CompareModels_Record(&a->compare, run,
                            Renderer_EnvelopeBuffer(a->renderer).vertex_capacity / 4)) {
    a->status = 1;
    return false;
  }
  if (!CompareModels_Next(&a->compare, &a->scene, a->renderer)) {
    CompareModels_Print(&a->compare, a->scene, *a->display);
    return false;
  }
  a->draw_metaballs = a->compare.metaballs;
  DemoStats_Clear(&a->stats);
  return DemoRun_Begin<R>(a);
}

// ---- the callbacks ---------------------------------------------------------------------

bool OpenRenderer(DemoApp* a) {
  char error[512];
  // Sized for the conventional model (m switches to it) at the N the run will use.
  RenderRun run{};
  run.particles_per_ml = a->options.compare_per_ml;
  RenderConfig config = RenderConfig_ForRun(a->scene, run);
  if (a->options.metaballs || a->options.compare_per_ml > 0) {
    // Marching cubes share vertices among about six triangles: the largest buffer, and six
    // indices a vertex.
    config.falling_vertices = kRenderEnvelopeMaxVertices;
    config.falling_indices = 6 * kRenderEnvelopeMaxVertices;
  }
  if (a->options.metaballs || a->options.compare_per_ml > 0) {
    const size_t n = (kDemoMetaballBytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
    a->metaball_scratch.reset(new std::max_align_t[n]);
    a->metaball_bytes = n * sizeof(std::max_align_t);
  } else {
    a->metaball_scratch.reset();
    a->metaball_bytes = 0;
  }
  a->metaballs = RenderMetaballs{Metaballs_DefaultDesc(), a->metaball_scratch.get(),
                                 a->metaball_bytes, MetaballStats{}};
  a->metaballs.desc.cell_um = a->options.mc_cell_um;
  a->draw_metaballs = a->options.metaballs;
  a->renderer = Renderer_Create(a->scene, config, error, sizeof error);
  if (a->renderer == nullptr) {
    fprintf(stderr, "shizuku-demo: %s\n", error);
    return false;
  }
  *Renderer_Layers(a->renderer) = a->options.layers;
  Camera* camera = Renderer_Camera(a->renderer);
  *camera = Render_DefaultCamera(a->scene, a->display->width, a->display->height);
  a->input.display = a->display;
  a->input.camera = camera;
  a->input.queue = &a->commands;
  a->input.orbit = OrbitCamera_Of(*camera);
  return true;
}

// --out, --record, --touch, --tracker: 0, or the exit status after one line.
int OpenOutputsAndDevices(DemoApp* a) {
  const DemoOptions& o = a->options;
  char error[512];
  const char* dir = o.out;
  if (dir == nullptr && a->headless && !o.bench) dir = "shizuku-frames";
  if (dir != nullptr) {
    if (!FrameFiles_MakeDir(dir, error, sizeof error)) {  // --out names no directory
      fprintf(stderr, "shizuku-demo: --out: %s\n", error);
      return 2;
    }
    if (!FrameFiles_Open(&a->files, dir, a->display->width, a->display->height, error,
                         sizeof error)) {
      fprintf(stderr, "shizuku-demo: %s\n", error);
      return 1;
    }
    if (a->headless) ContactSheet_Open(&a->contact, a->display->width, a->display->height);
  }
  if (o.record != nullptr) {
    char info[160];
    snprintf(info, sizeof info, "scene %s real %s step_hz %d", a->scene.name, o.real,
             a->scene.step_hz);
    if (!CommandQueue_OpenRecord(&a->commands, o.record, info, error, sizeof error)) {
      fprintf(stderr, "shizuku-demo: --record: %s\n", error);
      return 2;
    }
  }
  int rc = DemoInput_OpenDevices(&a->input, o.touch, o.tracker, o.tracker_config,
                                 MonotonicNs() / 1000000, error, sizeof error);
  if (rc == 0 && o.touch_replay != nullptr) {
    rc = DemoInput_OpenTouchReplay(&a->input, o.touch_replay, error, sizeof error);
  }
  if (rc != 0) fprintf(stderr, "shizuku-demo: %s\n", error);
  return rc;
}

template <class R>
bool Init(void* user, Platform* display) {
  DemoApp* a = static_cast<DemoApp*>(user);
  const DemoOptions& o = a->options;
  a->display = display;
  if (o.msaa > 0 && display->samples < o.msaa) {
    printf("shizuku-demo: --msaa %d: %s gives %d samples\n", o.msaa, display->name,
           display->samples);
  }
  a->headless = strcmp(display->name, "surfaceless") == 0;
  if (a->headless && (o.touch != nullptr || o.tracker != nullptr)) {
    fprintf(stderr,
            "shizuku-demo: --touch and --tracker need a live run (a window or drm); a headless "
            "run takes its input from --input\n");
    a->status = 2;
    return false;
  }
  if (!OpenRenderer(a)) {
    a->status = 1;
    return false;
  }
  a->status = OpenOutputsAndDevices(a);
  if (a->status != 0) return false;
  a->comparing = o.compare_per_ml > 0;
  if (a->comparing) {
    CompareModels_Begin(&a->compare, o.compare_per_ml, a->scene);
    CompareModels_Next(&a->compare, &a->scene, a->renderer);
    a->draw_metaballs = a->compare.metaballs;
  }
  a->metaballs.desc.max_bricks = Metaballs_BricksThatFit<R>(a->metaballs.desc, a->metaball_bytes);
  return DemoRun_Begin<R>(a);
}

template <class R>
bool Frame(void* user) {
  DemoApp* a = static_cast<DemoApp*>(user);
  const bool more = a->headless ? DemoRun_HeadlessFrame<R>(a) : DemoRun_WindowFrame<R>(a);
  if (more || a->status != 0 || !a->comparing || App_StopRequested()) return more;
  return NextComparison<R>(a);
}

template <class R>
void Event(void* user, const PlatformEvent& e) {
  DemoApp* a = static_cast<DemoApp*>(user);
  if (e.type == PlatformEventType::kKeyDown) {
    DemoInput_Key(&a->input, *DemoApp_World<R>(a), a->scene, e.key);
  } else if (e.type == PlatformEventType::kResize) {
    // A new shape (a phone turned, a window resized): the default view fitted to it again.
    Camera* camera = Renderer_Camera(a->renderer);
    *camera = Render_DefaultCamera(a->scene, e.x, e.y);
    a->input.orbit = OrbitCamera_Of(*camera);
    DemoInput_Pointer(&a->input, e);
  } else {
    DemoInput_Pointer(&a->input, e);
  }
}

template <class R>
int Cleanup(void* user) {
  DemoApp* a = static_cast<DemoApp*>(user);
  const DemoOptions& o = a->options;
  if (a->running) DemoRun_End<R>(a, a->status == 0 && !a->comparing);
  const bool recorded = a->commands.log.file != nullptr;
  if (!CommandQueue_Close(&a->commands, a->step)) {
    fprintf(stderr, "shizuku-demo: --record: cannot write %s\n", o.record);
    if (a->status == 0) a->status = 1;
  }
  if (recorded) printf("input log: %s\n", o.record);
  if (a->files.written > 0) {
    printf("frames: %s/frame_0000.png .. frame_%04d.png (%d files, %dx%d)\n", a->files.dir,
           a->files.written - 1, a->files.written, a->display->width, a->display->height);
  }
  char error[512];
  if (!ContactSheet_Write(a->contact, a->files.dir, error, sizeof error)) {
    fprintf(stderr, "shizuku-demo: %s\n", error);
    if (a->status == 0) a->status = 1;
  }
  DemoInput_Close(&a->input);
  Renderer_Destroy(a->renderer);
  a->renderer = nullptr;
  FrameFiles_Close(&a->files);
  ContactSheet_Close(&a->contact);
  return a->status;
}

template <class R>
App CallbacksOf(DemoApp* a) {
  return App{a, Init<R>, Frame<R>, Event<R>, Cleanup<R>};
}

}  // namespace

bool DemoApp_Prepare(DemoApp* a) {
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

App DemoApp_Callbacks(DemoApp* app) {
  if (app->options.compare_per_ml > 0) return CallbacksOf<Fixed>(app);
#if !defined(SHIZUKU_DEMO_FIXED_ONLY)
  const char* real = app->options.real;
  if (strcmp(real, "float") == 0) return CallbacksOf<float>(app);
  if (strcmp(real, "double") == 0) return CallbacksOf<double>(app);
#endif
  return CallbacksOf<Fixed>(app);
}

}  // namespace shizuku
