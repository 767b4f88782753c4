#include "platform/demo/demo_app.h"

#include <GLES2/gl2.h>

#include <cstdio>
#include <cstring>

#include "shizuku/envelope.h"
#include "shizuku/real.h"

namespace shizuku {
namespace {

template <class R>
World<R>* WorldOf(DemoApp* a);
template <>
World<Fixed>* WorldOf(DemoApp* a) {
  return &a->world_fixed;
}
template <>
World<float>* WorldOf(DemoApp* a) {
  return &a->world_float;
}
template <>
World<double>* WorldOf(DemoApp* a) {
  return &a->world_double;
}

template <class R>
bool InitWorld(DemoApp* a, World<R>* w) {
  const WorldError e = w->Init(a->scene, a->world_buffer, sizeof a->world_buffer);
  if (e != WorldError::kOk) {
    fprintf(stderr, "shizuku-demo: %s: %s\n", a->options.scene, WorldError_Text(e));
    a->status = 1;
    return false;
  }
  if (a->options.loop && a->scene.duration.e6 > 0) w->SetLoop(a->scene.duration.e6);
  Control_Reset(&a->input.control);
  PuddleState_Init(&a->puddle, a->scene);
  return true;
}

// One command, before the step a->step (the queue has logged it with that step).
template <class R>
bool Apply(DemoApp* a, World<R>* w, const InputRecord& r) {
  switch (r.kind) {
    case InputKind::kPose:
    case InputKind::kTap:
      if (!Input_Apply(w, r) && r.kind == InputKind::kPose && !a->told_not_movable) {
        fprintf(stderr,
                "shizuku-demo: container %d cannot be moved by input (not movable, or the core "
                "has no World::SetContainerPose)\n",
                r.index);
        a->told_not_movable = true;
      }
      return true;
    case InputKind::kReset:
      return InitWorld(a, w);
    case InputKind::kModel:
      a->scene.model = r.on ? ModelKind::kConventional : ModelKind::kKey;
      return InitWorld(a, w);
    case InputKind::kSplash:
      if (r.on) {
        a->scene.features |= kFeatureSplash;
      } else {
        a->scene.features &= ~static_cast<uint32_t>(kFeatureSplash);
      }
      return true;
    case InputKind::kEnd:
      return true;
  }
  return true;
}

template <class R>
bool StepOnce(DemoApp* a, World<R>* w) {
  bool applied = true;
  const bool read = CommandQueue_Take(
      &a->commands, a->step, [&](const InputRecord& r) { applied = applied && Apply(a, w, r); });
  if (!read) {
    fprintf(stderr, "shizuku-demo: %s\n", a->commands.reader.error);
    a->status = 2;
  }
  if (!read || !applied) return false;
  const int64_t t0 = MonotonicNs();
  w->Step();
  const int64_t dt = MonotonicNs() - t0;
  a->stats.steps.Add(static_cast<double>(dt) / 1e3);
  a->stats.falling_ns[0] += dt;
  ++a->step;
  return true;
}

template <class R>
void Draw(DemoApp* a, World<R>* w) {
  a->mesh = Renderer_EnvelopeBuffer(a->renderer);
  Control_Sync(&a->input.control, *w);
  const int64_t t0 = MonotonicNs();
  RenderFrame_FromWorld(*w, &a->mesh, &a->puddle, &a->frame, Renderer_Camera(a->renderer));
  a->stats.falling_ns[1] += MonotonicNs() - t0;
  a->frame.selected = a->headless ? -1 : a->input.control.selected;
  a->frame.hud = nullptr;
  if (a->input.hud) {
    if (!a->headless) DemoStats_RefreshHud(&a->stats, MonotonicNs());
    const HudFacts facts{a->scene.name,
                         a->headless,
                         a->commands.replay,
                         a->step,
                         a->scene.step_hz,
                         a->stats.fps_smooth,
                         a->stats.hud_frame_ms,
                         a->stats.hud_step_us,
                         a->input.control.selected};
    a->frame.hud = Hud_Build(&a->hud, facts, *w);
  }
  Renderer_Draw(a->renderer, a->frame, a->display->width, a->display->height);
  const RenderStats stats = Renderer_Stats(a->renderer);
  a->stats.falling_ns[2] += stats.falling_pass_ns;
  DemoStats_Dropped(&a->stats, stats.envelope_segments_dropped);
}

bool WriteFrame(DemoApp* a, int index) {
  char error[512];
  if (FrameFiles_Write(&a->files, a->display, index, error, sizeof error)) return true;
  fprintf(stderr, "shizuku-demo: %s\n", error);
  a->status = 1;
  return false;
}

// A run: the world from the scene, the steps it lasts and, headless, its frames.
template <class R>
bool BeginRun(DemoApp* a) {
  World<R>* w = WorldOf<R>(a);
  if (!InitWorld(a, w)) return false;
  const DemoOptions& o = a->options;
  const int hz = a->scene.step_hz;
  a->step = 0;
  a->frame_index = 0;
  a->total_steps = -1;  // until quit
  if (o.seconds >= 0) {
    a->total_steps = static_cast<int64_t>(o.seconds * hz + 0.5);
  } else if (a->commands.replay && a->commands.reader.end_step >= 0) {
    a->total_steps = a->commands.reader.end_step;
  } else if (a->headless) {
    a->total_steps =
        static_cast<int64_t>(static_cast<double>(a->scene.duration.e6) / 1e6 * hz + 0.5);
  }
  if (a->headless) {
    const int64_t most = a->total_steps + 1;
    const int64_t frames = o.bench ? most : o.frames > 0 ? o.frames : 60;
    a->planned_frames = static_cast<int>(frames < most ? frames : most);
  }
  a->clock = StepClock(hz, kMaxStepsPerFrame);
  a->start_ns = a->frame_start_ns = MonotonicNs();
  a->running = true;
  return true;
}

// Headless: the steps up to frame k of the frames spread evenly over the run (the first shows
// the start, the last the end), drawn, then written with its contact-sheet tile.
template <class R>
bool HeadlessFrame(DemoApp* a, World<R>* w) {
  const int k = a->frame_index, frames = a->planned_frames;
  const int64_t total = a->total_steps;
  const int64_t target = frames == 1 ? total : (k * total + (frames - 1) / 2) / (frames - 1);
  const int64_t t0 = MonotonicNs();
  while (a->step < target && !App_StopRequested()) {
    if (!StepOnce(a, w)) return false;
  }
  Draw(a, w);
  glFinish();
  a->stats.frames.Add(static_cast<double>(MonotonicNs() - t0) / 1e6);
  if (!a->options.bench) {
    if (!WriteFrame(a, k)) return false;
    const VolumeLedger l = w->Ledger();
    ContactSheet_Offer(&a->contact, k, frames, l.falling_ul + l.droplets_ul, a->files.rgb,
                       a->display->width, a->display->height,
                       static_cast<double>(w->time_us()) / 1e6);
  }
  return ++a->frame_index < frames;
}

// A window frame: whole steps for the real time since the last frame, then the draw (the
// platform swaps after it). A frame lasts from its start to the next one's.
template <class R>
bool WindowFrame(DemoApp* a, World<R>* w) {
  const int64_t start = MonotonicNs();
  if (a->frame_index > 0)
    DemoStats_WindowFrame(&a->stats, start - a->frame_start_ns, a->frame_index > 1);
  const int steps = a->clock.StepsFor((start - a->frame_start_ns) / 1000);
  a->frame_start_ns = start;
  DemoInput_PollDevices(&a->input, start / 1000000);
  const int64_t total = a->total_steps;
  for (int i = 0; i < steps && (total < 0 || a->step < total); ++i) {
    if (!StepOnce(a, w)) return false;
  }
  Draw(a, w);
  a->stats.work.Add(static_cast<double>(MonotonicNs() - start) / 1e6);
  if (a->options.out != nullptr && !WriteFrame(a, a->frame_index)) return false;
  ++a->frame_index;
  return !a->input.quit && (total < 0 || a->step < total);
}

template <class R>
void PrintRun(DemoApp* a, const World<R>& w) {
  const double wall = static_cast<double>(MonotonicNs() - a->start_ns) / 1e9;
  printf("shizuku-demo: %s (%s, %s model) on %s %dx%d: %lld steps, %.2f s simulated in %.2f s\n",
         a->scene.name, RealName<R>(),
         w.model() == ModelKind::kConventional ? "conventional" : "key-particle", a->display->name,
         a->display->width, a->display->height, static_cast<long long>(a->step),
         static_cast<double>(a->step) / a->scene.step_hz, wall);
  DemoStats_Print(a->stats, a->headless);
  for (int i = 0; i < w.container_count(); ++i) {
    const ContainerState<R>& c = w.container(i);
    printf("container %s: %.1f mL at %.2f %.2f %.2f\n", c.name,
           static_cast<double>(c.volume_ul) / 1000.0, ToDouble(c.pose.position.x),
           ToDouble(c.pose.position.y), ToDouble(c.pose.position.z));
  }
  printf("volume error %lld uL\n", static_cast<long long>(w.Ledger().error_ul));
  if (a->stats.frames_dropping > 0) {
    printf(
        "falling liquid not all drawn in %lld frames (at most %u parts left out of one: the "
        "renderer's buffer holds %u vertices)\n",
        static_cast<long long>(a->stats.frames_dropping), a->stats.most_dropped,
        Renderer_EnvelopeBuffer(a->renderer).vertex_capacity);
  }
  printf("state_hash %016llx\n", static_cast<unsigned long long>(w.StateHash()));
  if (a->commands.dropped > 0) {
    printf("input: %llu commands dropped (queue full)\n",
           static_cast<unsigned long long>(a->commands.dropped));
  }
  DemoInput_PrintDevices(a->input);
}

// The end of a run: a window's last frame (it lasted until now) and the report.
template <class R>
void EndRun(DemoApp* a, bool report) {
  a->running = false;
  if (!a->headless) {
    if (a->frame_index > 1)
      DemoStats_WindowFrame(&a->stats, MonotonicNs() - a->frame_start_ns, true);
    if (a->clock.dropped_steps() > 0) {
      printf(
          "shizuku-demo: %lld steps of real time were not simulated (frames slower than %d "
          "steps)\n",
          static_cast<long long>(a->clock.dropped_steps()), kMaxStepsPerFrame);
    }
  }
  if (report) PrintRun(a, *WorldOf<R>(a));
}

// --compare-models: the run just ended counts, then the next begins; after the last, the
// table.
template <class R>
bool NextComparison(DemoApp* a) {
  EndRun<R>(a, false);
  CompareRun run{};
  run.frames = a->stats.frames.count();
  run.frame_median_ms = a->stats.frames.median();
  run.frame_mean_ms = a->stats.frames.mean();
  for (int k = 0; k < 3; ++k) run.falling_ns[k] = a->stats.falling_ns[k];
  run.volume_error_ul = WorldOf<R>(a)->Ledger().error_ul;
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
  DemoStats_Clear(&a->stats);
  return BeginRun<R>(a);
}

// ---- the callbacks ---------------------------------------------------------------------

bool OpenRenderer(DemoApp* a) {
  char error[512];
  // Sized for the conventional model (m switches to it) at the N the run will use.
  RenderRun run{};
  run.particles_per_ml = a->options.compare_per_ml;
  a->renderer = Renderer_Create(a->scene, RenderConfig_ForRun(a->scene, run), error, sizeof error);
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
  const int rc = DemoInput_OpenDevices(&a->input, o.touch, o.tracker, o.tracker_config,
                                       MonotonicNs() / 1000000, error, sizeof error);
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
  }
  return BeginRun<R>(a);
}

template <class R>
bool Frame(void* user) {
  DemoApp* a = static_cast<DemoApp*>(user);
  World<R>* w = WorldOf<R>(a);
  const bool more = a->headless ? HeadlessFrame(a, w) : WindowFrame(a, w);
  if (more || a->status != 0 || !a->comparing || App_StopRequested()) return more;
  return NextComparison<R>(a);
}

template <class R>
void Event(void* user, const PlatformEvent& e) {
  DemoApp* a = static_cast<DemoApp*>(user);
  if (e.type == PlatformEventType::kKeyDown) {
    DemoInput_Key(&a->input, *WorldOf<R>(a), a->scene, e.key);
  } else {
    DemoInput_Pointer(&a->input, e);
  }
}

template <class R>
int Cleanup(void* user) {
  DemoApp* a = static_cast<DemoApp*>(user);
  const DemoOptions& o = a->options;
  if (a->running) EndRun<R>(a, a->status == 0 && !a->comparing);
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

App DemoApp_Callbacks(DemoApp* app) {
  const char* real = app->options.real;
  if (app->options.compare_per_ml > 0) return CallbacksOf<Fixed>(app);
  if (strcmp(real, "float") == 0) return CallbacksOf<float>(app);
  if (strcmp(real, "double") == 0) return CallbacksOf<double>(app);
  return CallbacksOf<Fixed>(app);
}

}  // namespace shizuku
