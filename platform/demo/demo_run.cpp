#include "platform/demo/demo_run.h"

#include <GLES2/gl2.h>

#include <cstdio>

#include "shizuku/envelope.h"
#include "shizuku/real.h"

namespace shizuku {

template <>
World<Fixed>* DemoApp_World(DemoApp* a) {
  return &a->world_fixed;
}
template <>
World<float>* DemoApp_World(DemoApp* a) {
  return &a->world_float;
}
template <>
World<double>* DemoApp_World(DemoApp* a) {
  return &a->world_double;
}

namespace {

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
  // A new world may reuse the old one's grids' addresses and versions: convert afresh.
  for (int i = 0; i < kMaxContainers; ++i) a->dye_grids.field[i] = nullptr;
  return true;
}

// One command, before the step a->step (the queue has logged it with that step).
template <class R>
bool Apply(DemoApp* a, World<R>* w, const InputRecord& r) {
  switch (r.kind) {
    case InputKind::kPose:
    case InputKind::kRodPose:
    case InputKind::kTap: {
      if (Input_Apply(w, r)) return true;
      // Each kind noted the first time, all counted (rod poses with the poses).
      const char* what = "container";
      const char* why = "cannot be moved by input (no such container, or not movable)";
      bool first = a->skipped_poses - a->skipped_rod_poses == 0;
      if (r.kind == InputKind::kRodPose) {
        what = "rod";
        why = "cannot be moved by input (no such rod, or not movable)";
        first = a->skipped_rod_poses++ == 0;
      } else if (r.kind == InputKind::kTap) {
        what = "tap";
        why = "cannot be opened or closed by input (no such tap)";
        first = a->skipped_taps == 0;
      }
      ++*(r.kind == InputKind::kTap ? &a->skipped_taps : &a->skipped_poses);
      if (first) {
        fprintf(stderr, "shizuku-demo: %s %d %s (such commands are skipped and counted)\n", what,
                r.index, why);
      }
      return true;
    }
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
  // A touch recording at its own timing: what it did up to this step's time comes first.
  DemoInput_ReplayTouch(&a->input, a->step * 1000000 / a->scene.step_hz);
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
  RenderFrame_FromWorld(*w, &a->mesh, &a->puddle, &a->frame, Renderer_Camera(a->renderer),
                        &a->dye_grids, a->draw_metaballs ? &a->metaballs : nullptr);
  a->stats.falling_ns[1] += MonotonicNs() - t0;
  // The renderer highlights a container's rim; a selected rod is named by the heads-up text.
  const Control& control = a->input.control;
  const bool container = control.selected >= 0 && !Control_IsRod(&control, control.selected);
  a->frame.selected = a->headless || !container ? -1 : control.selected;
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
                         a->input.control.selected,
                         a->input.control.container_count};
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

template <class R>
void PrintRun(DemoApp* a, const World<R>& w) {
  const double wall = static_cast<double>(MonotonicNs() - a->start_ns) / 1e9;
  printf("shizuku-demo: %s (%s, %s model) on %s %dx%d: %lld steps, %.2f s simulated in %.2f s\n",
         a->scene.name, RealName<R>(),
         w.model() == ModelKind::kConventional ? "conventional" : "key-particle", a->display->name,
         a->display->width, a->display->height, static_cast<long long>(a->step),
         static_cast<double>(a->step) / a->scene.step_hz, wall);
  DemoStats_Print(a->stats, a->headless);
  const bool chemistry = (w.features() & kFeatureChemistry) != 0;
  for (int i = 0; i < w.container_count(); ++i) {
    const ContainerState<R>& c = w.container(i);
    printf("container %s: %.1f mL at %.2f %.2f %.2f", c.name,
           static_cast<double>(c.volume_ul) / 1000.0, ToDouble(c.pose.position.x),
           ToDouble(c.pose.position.y), ToDouble(c.pose.position.z));
    if (chemistry) printf(", pH %.3f", ToDouble(w.ContainerPh(i)));
    putchar('\n');
  }
  for (int k = 0; k < w.rod_count(); ++k) {
    const RodState<R>& r = w.rod(k);
    printf("rod %s at %.2f %.2f %.2f\n", r.name, ToDouble(r.pose.position.x),
           ToDouble(r.pose.position.y), ToDouble(r.pose.position.z));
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
  if (a->skipped_rod_poses > 0) {
    printf(
        "input: %llu pose (%llu rod) and %llu tap commands skipped (no such container, rod or "
        "tap, or not movable)\n",
        static_cast<unsigned long long>(a->skipped_poses),
        static_cast<unsigned long long>(a->skipped_rod_poses),
        static_cast<unsigned long long>(a->skipped_taps));
  } else if (a->skipped_poses > 0 || a->skipped_taps > 0) {
    printf(
        "input: %llu pose and %llu tap commands skipped (no such container or tap, or not "
        "movable)\n",
        static_cast<unsigned long long>(a->skipped_poses),
        static_cast<unsigned long long>(a->skipped_taps));
  }
  if (a->commands.dropped > 0) {
    printf("input: %llu commands dropped (queue full)\n",
           static_cast<unsigned long long>(a->commands.dropped));
  }
  DemoInput_PrintDevices(a->input);
}

}  // namespace

// A run: the world from the scene, the steps it lasts and, headless, its frames.
template <class R>
bool DemoRun_Begin(DemoApp* a) {
  World<R>* w = DemoApp_World<R>(a);
  if (!InitWorld(a, w)) return false;
  const DemoOptions& o = a->options;
  const int hz = a->scene.step_hz;
  a->step = 0;
  a->frame_index = 0;
  a->total_steps = -1;  // until quit
  if (o.steps >= 0) {
    a->total_steps = o.steps;
  } else if (o.seconds >= 0) {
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
bool DemoRun_HeadlessFrame(DemoApp* a) {
  World<R>* w = DemoApp_World<R>(a);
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
bool DemoRun_WindowFrame(DemoApp* a) {
  World<R>* w = DemoApp_World<R>(a);
  const int64_t start = MonotonicNs();
  if (a->frame_index > 0)
    DemoStats_WindowFrame(&a->stats, start - a->frame_start_ns, a->frame_index > 1);
  // --steps: all of them in this frame, as fast as they go (the frame drawn at the end stays).
  const int64_t timed = a->clock.StepsFor((start - a->frame_start_ns) / 1000);
  const int64_t steps = a->options.steps >= 0 ? a->total_steps - a->step : timed;
  a->frame_start_ns = start;
  DemoInput_PollDevices(&a->input, start / 1000000);
  const int64_t total = a->total_steps;
  for (int64_t i = 0; i < steps && (total < 0 || a->step < total); ++i) {
    if (!StepOnce(a, w)) return false;
  }
  Draw(a, w);
  a->stats.work.Add(static_cast<double>(MonotonicNs() - start) / 1e6);
  if (a->options.out != nullptr && !WriteFrame(a, a->frame_index)) return false;
  ++a->frame_index;
  return !a->input.quit && (total < 0 || a->step < total);
}

// The end of a run: a window's last frame (it lasted until now) and the report.
template <class R>
void DemoRun_End(DemoApp* a, bool report) {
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
  if (report) PrintRun(a, *DemoApp_World<R>(a));
}

#define SHIZUKU_DEMO_RUN(R)                         \
  template bool DemoRun_Begin<R>(DemoApp*);         \
  template bool DemoRun_HeadlessFrame<R>(DemoApp*); \
  template bool DemoRun_WindowFrame<R>(DemoApp*);   \
  template void DemoRun_End<R>(DemoApp*, bool);
SHIZUKU_DEMO_RUN(Fixed)
SHIZUKU_DEMO_RUN(float)
SHIZUKU_DEMO_RUN(double)
#undef SHIZUKU_DEMO_RUN

}  // namespace shizuku
